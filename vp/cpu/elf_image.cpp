#include "elf_image.h"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "vp/config/units.h"

namespace vp {

namespace {

template <typename Fail>
void read_symbols(const std::string& file, const Elf32_Ehdr& eh, Fail fail,
                  std::map<std::string, ElfSymbol>& out) {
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
  for (unsigned i = 0; i < eh.e_shnum; ++i) {
    const Elf32_Shdr symtab = section(i);
    if (symtab.sh_type != SHT_SYMTAB) continue;
    if (symtab.sh_link >= eh.e_shnum) fail("symbol table names a missing string table");
    const Elf32_Shdr strtab = section(symtab.sh_link);
    // A NOBITS or other section has no names in the file to read.
    if (strtab.sh_type != SHT_STRTAB)
      fail("symbol table's string table (section " + std::to_string(symtab.sh_link) +
           ") is not SHT_STRTAB (type " + std::to_string(strtab.sh_type) + ")");
    const char* names = file.data() + strtab.sh_offset;
    for (uint32_t at = 0; at + sizeof(Elf32_Sym) <= symtab.sh_size; at += sizeof(Elf32_Sym)) {
      Elf32_Sym sym;
      std::memcpy(&sym, file.data() + symtab.sh_offset + at, sizeof sym);
      const unsigned type = ELF32_ST_TYPE(sym.st_info);
      if ((type != STT_OBJECT && type != STT_FUNC) || sym.st_shndx == SHN_UNDEF) continue;
      if (sym.st_name >= strtab.sh_size) fail("symbol name beyond its string table");
      const size_t length = strnlen(names + sym.st_name, strtab.sh_size - sym.st_name);
      if (length == strtab.sh_size - sym.st_name) fail("unterminated symbol name");
      const bool function = type == STT_FUNC;
      out.emplace(std::string(names + sym.st_name, length),
                  ElfSymbol{function ? sym.st_value & ~1u : sym.st_value, sym.st_size, function});
    }
  }
}

}  // namespace

ElfImage load_elf(const std::string& path, uint64_t ram_base, uint64_t ram_size) {
  auto fail = [&](const std::string& what) -> void {
    throw std::runtime_error(path + ": " + what);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open the firmware file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string file = buffer.str();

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
  read_symbols(file, eh, fail, image.symbols);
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
