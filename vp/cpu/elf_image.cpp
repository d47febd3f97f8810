#include "elf_image.h"

#include <elf.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "vp/config/units.h"

namespace vp {

namespace {

// The section headers: the symbol table and the firmware's platform needs.
template <typename Fail>
void read_sections(const std::string& file, const Elf32_Ehdr& eh, Fail fail, ElfImage& image) {
  if (eh.e_shoff == 0 || eh.e_shnum == 0) return;  // no section headers: stripped
  if (eh.e_shentsize != sizeof(Elf32_Shdr)) fail("unexpected section header size");
  if (static_cast<uint64_t>(eh.e_shoff) + static_cast<uint64_t>(eh.e_shnum) * sizeof(Elf32_Shdr) >
      file.size()) {
    fail("section headers beyond the end of the file");
  }
  auto section = [&](unsigned i) {
    Elf32_Shdr sh;
    std::memcpy(&sh, file.data() + eh.e_shoff + i * sizeof(Elf32_Shdr), sizeof sh);
    if (sh.sh_type != SHT_NOBITS && static_cast<uint64_t>(sh.sh_offset) + sh.sh_size > file.size())
      fail("section " + std::to_string(i) + " beyond the end of the file");
    return sh;
  };
  // A string of `table` (a SHT_STRTAB section) at `offset`, terminated inside it.
  auto string_at = [&](const Elf32_Shdr& table, uint32_t offset, const char* what) {
    if (offset >= table.sh_size) fail(std::string(what) + " beyond its string table");
    const char* start = file.data() + table.sh_offset + offset;
    const size_t length = strnlen(start, table.sh_size - offset);
    if (length == table.sh_size - offset) fail(std::string("unterminated ") + what);
    return std::string(start, length);
  };
  auto string_table = [&](unsigned i, const char* owner) {
    if (i >= eh.e_shnum) fail(std::string(owner) + " names a missing string table");
    const Elf32_Shdr table = section(i);
    // A NOBITS or other section has no names in the file to read.
    if (table.sh_type != SHT_STRTAB)
      fail(std::string(owner) + "'s string table (section " + std::to_string(i) +
           ") is not SHT_STRTAB (type " + std::to_string(table.sh_type) + ")");
    return table;
  };
  const bool named = eh.e_shstrndx != SHN_UNDEF;
  const Elf32_Shdr section_names =
      named ? string_table(eh.e_shstrndx, "section header table") : Elf32_Shdr{};
  for (unsigned i = 0; i < eh.e_shnum; ++i) {
    const Elf32_Shdr sh = section(i);
    if (named && sh.sh_type == SHT_PROGBITS &&
        string_at(section_names, sh.sh_name, "section name") == kNeedsSection) {
      // NUL-terminated records, the last one terminated too.
      const char* records = file.data() + sh.sh_offset;
      if (sh.sh_size != 0 && records[sh.sh_size - 1] != '\0')
        fail(std::string(kNeedsSection) + ": unterminated record");
      for (uint32_t at = 0; at < sh.sh_size;) {
        const std::string record(records + at);
        at += static_cast<uint32_t>(record.size()) + 1;
        if (!record.empty()) image.needs.push_back(record);
      }
    }
    if (sh.sh_type != SHT_SYMTAB) continue;
    const Elf32_Shdr strtab = string_table(sh.sh_link, "symbol table");
    for (uint32_t at = 0; at + sizeof(Elf32_Sym) <= sh.sh_size; at += sizeof(Elf32_Sym)) {
      Elf32_Sym sym;
      std::memcpy(&sym, file.data() + sh.sh_offset + at, sizeof sym);
      const unsigned type = ELF32_ST_TYPE(sym.st_info);
      if ((type != STT_OBJECT && type != STT_FUNC) || sym.st_shndx == SHN_UNDEF) continue;
      const std::string name = string_at(strtab, sym.st_name, "symbol name");
      const bool function = type == STT_FUNC;
      image.symbols.emplace(
          name, ElfSymbol{function ? sym.st_value & ~1u : sym.st_value, sym.st_size, function});
    }
  }
}

}  // namespace

ElfImage load_elf(const std::string& path, uint64_t ram_base, uint64_t ram_size) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(path + ": cannot open the firmware file");
  // One read of the whole file: the C++ firmware's debug information makes
  // it tens of MB, which a stream copy into a stringstream took 100 ms over.
  const std::streamoff size = in.tellg();
  std::string file(static_cast<size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.seekg(0);
  if (size < 0 || !in.read(file.data(), size))
    throw std::runtime_error(path + ": cannot read the firmware file");
  return parse_elf(file, path, ram_base, ram_size);
}

ElfImage parse_elf(const std::string& file, const std::string& path, uint64_t ram_base,
                   uint64_t ram_size) {
  auto fail = [&](const std::string& what) -> void {
    throw std::runtime_error(path + ": " + what);
  };

  if (file.size() < EI_NIDENT || std::memcmp(file.data(), ELFMAG, SELFMAG) != 0)
    fail("not an ELF file");
  if (static_cast<unsigned char>(file[EI_CLASS]) != ELFCLASS32)
    fail("not a 32-bit ELF (ELFCLASS32) file");
  if (static_cast<unsigned char>(file[EI_DATA]) != ELFDATA2LSB)
    fail("not a little-endian ELF file");
  if (file.size() < sizeof(Elf32_Ehdr)) fail("truncated ELF header");
  Elf32_Ehdr eh;
  std::memcpy(&eh, file.data(), sizeof eh);
  if (eh.e_machine != EM_ARM)
    fail("not an ARM executable (e_machine " + std::to_string(eh.e_machine) + ")");
  if (eh.e_type != ET_EXEC) fail("not an executable (e_type " + std::to_string(eh.e_type) + ")");
  if (eh.e_phentsize != sizeof(Elf32_Phdr)) fail("unexpected program header size");
  if (static_cast<uint64_t>(eh.e_phoff) + static_cast<uint64_t>(eh.e_phnum) * sizeof(Elf32_Phdr) >
      file.size()) {
    fail("program headers beyond the end of the file");
  }

  ElfImage image;
  image.entry = eh.e_entry;
  bool entry_inside = false;
  for (unsigned i = 0; i < eh.e_phnum; ++i) {
    Elf32_Phdr ph;
    std::memcpy(&ph, file.data() + eh.e_phoff + i * sizeof(Elf32_Phdr), sizeof ph);
    if (ph.p_type != PT_LOAD || ph.p_memsz == 0) continue;
    const std::string which = "segment " + std::to_string(i) + " at " + format_hex(ph.p_paddr);
    if (ph.p_filesz > ph.p_memsz) fail(which + ": file size larger than memory size");
    if (static_cast<uint64_t>(ph.p_offset) + ph.p_filesz > file.size())
      fail(which + ": data beyond the end of the file");
    if (ph.p_paddr < ram_base ||
        static_cast<uint64_t>(ph.p_paddr) + ph.p_memsz > ram_base + ram_size) {
      fail(which + " (" + std::to_string(ph.p_memsz) + " bytes) is outside RAM [" +
           format_hex(ram_base) + ", " + format_hex(ram_base + ram_size) + ")");
    }
    ElfSegment seg;
    seg.address = ph.p_paddr;
    seg.memory_size = ph.p_memsz;
    seg.executable = (ph.p_flags & PF_X) != 0;
    seg.bytes.assign(file.begin() + ph.p_offset, file.begin() + ph.p_offset + ph.p_filesz);
    const uint64_t entry = image.entry & ~1u;
    if (seg.executable && entry >= seg.address && entry < uint64_t{seg.address} + seg.memory_size)
      entry_inside = true;
    image.segments.push_back(std::move(seg));
  }
  if (image.segments.empty()) fail("no loadable segments");
  read_sections(file, eh, fail, image);
  if (!entry_inside)
    fail("entry point " + format_hex(image.entry) + " is not in an executable segment");
  return image;
}

std::string dump_symbol_problem(const ElfImage& image, const std::string& symbol,
                                const std::string& path, uint64_t ram_base, uint64_t ram_size) {
  const auto found = image.symbols.find(symbol);
  if (found == image.symbols.end()) return "no symbol '" + symbol + "' in " + path;
  const ElfSymbol& s = found->second;
  if (s.function || s.size == 0)
    return "'" + symbol + "' in " + path + " is not a data object with a size";
  if (s.address < ram_base || uint64_t{s.address} + s.size > ram_base + ram_size)
    return "'" + symbol + "' (" + format_hex(s.address) + ", " + std::to_string(s.size) +
           " bytes) is not in the DDR";
  return {};
}

}  // namespace vp
