// The firmware loader: the real hello.elf loads where its linker script puts
// it; anything that is not a 32-bit little-endian ARM executable inside RAM
// is refused with the file and the reason.
#include <elf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "vp/cpu/elf_image.h"
#include "vp/periph/memory_map.h"

namespace {
const std::string kHello = std::string(SLAMVP_FIRMWARE_DIR) + "/hello.elf";

std::string temp(const std::string& name, const std::string& bytes) {
  const auto p = (std::filesystem::temp_directory_path() / ("slamvp-elf-" + name)).string();
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string error_of(const std::string& path, uint64_t base = 0, uint64_t size = 512u << 20) {
  try {
    vp::load_elf(path, base, size);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST(ElfImage, LoadsTheHelloFirmwareAtItsLinkAddress) {
  const vp::ElfImage image = vp::load_elf(kHello, SLAMVP_DDR_BASE, 512u << 20);
  EXPECT_GE(image.entry, SLAMVP_FIRMWARE_BASE);
  EXPECT_LT(image.entry, SLAMVP_FIRMWARE_BASE + SLAMVP_FIRMWARE_SIZE);
  ASSERT_FALSE(image.segments.empty());
  EXPECT_EQ(image.segments.front().address, SLAMVP_FIRMWARE_BASE);  // vectors first
  EXPECT_TRUE(image.segments.front().executable);
  // The first vector is "ldr pc, [pc, #offset]" (ARM, 0xE59FF0xx).
  const auto& b = image.segments.front().bytes;
  ASSERT_GE(b.size(), 4u);
  EXPECT_EQ(b[3], 0xE5);
  EXPECT_EQ(b[2], 0x9F);
  EXPECT_EQ(b[1] & 0xF0, 0xF0);
}

TEST(ElfImage, RefusesWhatIsNotAnArmExecutableInRam) {
  EXPECT_EQ(error_of("/no/such/firmware.elf"),
            "/no/such/firmware.elf: cannot open the firmware file");
  const std::string junk = temp("junk", "this is not an ELF file at all");
  EXPECT_EQ(error_of(junk), junk + ": not an ELF file");
  // The host's own executable: a 64-bit x86 ELF.
  EXPECT_EQ(error_of(SLAMVP_BINARY),
            std::string(SLAMVP_BINARY) + ": not a 32-bit ELF (ELFCLASS32) file");
  // hello.elf cut short inside its segments.
  const std::string whole = file_bytes(kHello);
  const std::string cut = temp("cut", whole.substr(0, 600));
  EXPECT_NE(error_of(cut).find("beyond the end of the file"), std::string::npos) << error_of(cut);
  // A RAM window that does not hold the image.
  EXPECT_NE(error_of(kHello, 0x10000000, 0x1000).find("is outside RAM [0x10000000, 0x10001000)"),
            std::string::npos)
      << error_of(kHello, 0x10000000, 0x1000);
  // ELF32 but another machine (patch e_machine to 3, x86).
  std::string other = whole;
  other[18] = 3;
  other[19] = 0;
  EXPECT_EQ(error_of(temp("x86", other)),
            temp("x86", other) + ": not an ARM executable (e_machine 3)");
}

TEST(ElfImage, ReadsFunctionsAndDataObjectsFromTheSymbolTable) {
  const vp::ElfImage image = vp::load_elf(kHello, SLAMVP_DDR_BASE, 512u << 20);
  ASSERT_TRUE(image.symbols.count("main"));
  const vp::ElfSymbol main = image.symbols.at("main");
  EXPECT_TRUE(main.function);
  EXPECT_GT(main.size, 0u);
  EXPECT_GE(main.address, SLAMVP_FIRMWARE_BASE);
  EXPECT_LT(main.address, SLAMVP_FIRMWARE_BASE + SLAMVP_FIRMWARE_SIZE);
  EXPECT_EQ(main.address % 4, 0u);  // ARM code
  EXPECT_FALSE(image.symbols.count("no_such_symbol"));
}

namespace {
// hello.elf's section headers, to patch one.
struct Sections {
  Elf32_Ehdr header;
  std::vector<Elf32_Shdr> list;
  explicit Sections(const std::string& file) {
    std::memcpy(&header, file.data(), sizeof header);
    list.resize(header.e_shnum);
    std::memcpy(list.data(), file.data() + header.e_shoff, header.e_shnum * sizeof(Elf32_Shdr));
  }
  int index_of_type(uint32_t type) const {
    for (size_t i = 0; i < list.size(); ++i)
      if (list[i].sh_type == type) return static_cast<int>(i);
    return -1;
  }
  void write(std::string& file) const {
    std::memcpy(&file[header.e_shoff], list.data(), list.size() * sizeof(Elf32_Shdr));
  }
};
}  // namespace

TEST(ElfImage, ASymbolTableWhoseNamesAreNotAStringTableIsRefused) {
  // .symtab's sh_link pointing at .bss (SHT_NOBITS, no bytes in the file)
  // must be refused: read as names, it crashes in strnlen or reads past the
  // buffer.
  const std::string whole = file_bytes(kHello);
  Sections s(whole);
  const int symtab = s.index_of_type(SHT_SYMTAB), bss = s.index_of_type(SHT_NOBITS);
  ASSERT_GE(symtab, 0);
  ASSERT_GE(bss, 0);
  s.list[static_cast<size_t>(symtab)].sh_link = static_cast<uint32_t>(bss);
  std::string patched = whole;
  s.write(patched);
  const std::string path = temp("nobits-strtab", patched);
  EXPECT_EQ(error_of(path, SLAMVP_DDR_BASE), path + ": symbol table's string table (section " +
                                                 std::to_string(bss) +
                                                 ") is not SHT_STRTAB (type 8)");
  // The same with the NOBITS section made large and placed inside the file.
  s.list[static_cast<size_t>(bss)].sh_offset = 64;
  s.list[static_cast<size_t>(bss)].sh_size = 0x7fffffff;
  s.write(patched);
  EXPECT_NE(error_of(temp("nobits-strtab-big", patched), SLAMVP_DDR_BASE).find("not SHT_STRTAB"),
            std::string::npos);
}

TEST(ElfImage, RandomlyCorruptedFilesAreRefusedOrLoadedNeverReadPastTheirEnd) {
  // 3000 seeded corruptions of hello.elf's headers (1-4 bytes each in the
  // first 256 bytes and the section headers): each either loads or throws
  // the one-line error; under the sanitizer build any read past the file
  // fails the test.
  const std::string whole = file_bytes(kHello);
  const Sections s(whole);
  std::mt19937 random(15);
  const size_t shoff = s.header.e_shoff, shend = shoff + s.list.size() * sizeof(Elf32_Shdr);
  for (int n = 0; n < 3000; ++n) {
    std::string bad = whole;
    const int bytes = 1 + static_cast<int>(random() % 4);
    for (int k = 0; k < bytes; ++k) {
      const size_t at = random() % 2 ? random() % 256 : shoff + random() % (shend - shoff);
      bad[at] = static_cast<char>(random());
    }
    const std::string path = temp("corrupt", bad);
    try {
      vp::load_elf(path, SLAMVP_DDR_BASE, 512u << 20);
    } catch (const std::runtime_error& e) {
      ASSERT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(ElfImage, ReadsWhatTheFirmwareNeedsOfThePlatform) {
  // sw/apps/features declares its needs with needs.h: the VDMA and the IP
  // always, the DMA only for extraction in the IP.
  const vp::ElfImage features =
      vp::load_elf(std::string(SLAMVP_FIRMWARE_DIR) + "/features.elf", SLAMVP_DDR_BASE, 512u << 20);
  EXPECT_EQ(features.needs, (std::vector<std::string>{"vdma", "fast_brief", "dma extract=hw"}));
  // hello declares nothing: it needs no device.
  EXPECT_TRUE(vp::load_elf(kHello, SLAMVP_DDR_BASE, 512u << 20).needs.empty());
}

TEST(ElfImage, ANeedsSectionWithAnUnterminatedRecordIsRefused) {
  const std::string path = std::string(SLAMVP_FIRMWARE_DIR) + "/features.elf";
  std::string file = file_bytes(path);
  // The last record's terminating NUL, overwritten: a reader trusting it
  // would run past the section.
  const std::string last = std::string("dma extract=hw") + '\0';
  const size_t at = file.find(last);
  ASSERT_NE(at, std::string::npos);
  file[at + last.size() - 1] = 'X';
  EXPECT_EQ(error_of(temp("needs-unterminated", file), SLAMVP_DDR_BASE),
            temp("needs-unterminated", file) + ": .slamvp.needs: unterminated record");
}

TEST(ElfImage, ASymbolNameCutOffByTheEndOfItsStringTableIsRefused) {
  // The string table shortened to end just before the NUL of the last name
  // the loader reads: every other name is inside and terminated, that one
  // runs into the end of the table.
  const std::string whole = file_bytes(kHello);
  Sections s(whole);
  const int symtab = s.index_of_type(SHT_SYMTAB);
  ASSERT_GE(symtab, 0);
  const Elf32_Shdr& table = s.list[static_cast<size_t>(symtab)];
  const Elf32_Shdr& strtab = s.list[table.sh_link];
  uint32_t last = 0;
  for (uint32_t at = 0; at + sizeof(Elf32_Sym) <= table.sh_size; at += sizeof(Elf32_Sym)) {
    Elf32_Sym sym;
    std::memcpy(&sym, whole.data() + table.sh_offset + at, sizeof sym);
    const unsigned type = ELF32_ST_TYPE(sym.st_info);
    if ((type == STT_OBJECT || type == STT_FUNC) && sym.st_shndx != SHN_UNDEF)
      last = std::max(last, sym.st_name);
  }
  ASSERT_GT(last, 0u);
  const uint32_t length =
      static_cast<uint32_t>(std::strlen(whole.data() + strtab.sh_offset + last));
  s.list[table.sh_link].sh_size = last + length;  // the name's NUL now outside the table
  std::string patched = whole;
  s.write(patched);
  const std::string path = temp("cut-name", patched);
  EXPECT_EQ(error_of(path, SLAMVP_DDR_BASE), path + ": unterminated symbol name");
  // One byte more and the table holds the NUL: the file loads.
  s.list[table.sh_link].sh_size = last + length + 1;
  s.write(patched);
  EXPECT_EQ(error_of(temp("cut-name-ok", patched), SLAMVP_DDR_BASE), "");
}
