// Fuzz target: the firmware ELF loader (vp/cpu/elf_image.h) on any bytes.
// A hostile file must end in a std::runtime_error naming the file, never a
// crash, a read outside the buffer or a hang; a file it accepts must hold
// what the loader promises (segments inside the RAM, the entry in one).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "vp/cpu/elf_image.h"

namespace {

constexpr uint64_t kRamBase = 0x00100000;  // sw/bsp/link.ld's RAM
constexpr uint64_t kRamSize = 0x01F00000;

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "fuzz_elf: the loader accepted a file that %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file(reinterpret_cast<const char*>(data), size);
  try {
    const vp::ElfImage image = vp::parse_elf(file, "fuzz.elf", kRamBase, kRamSize);
    bool entry_inside = false;
    for (const vp::ElfSegment& segment : image.segments) {
      if (segment.address < kRamBase ||
          uint64_t{segment.address} + segment.memory_size > kRamBase + kRamSize)
        broken("has a segment outside the RAM");
      if (segment.bytes.size() > segment.memory_size)
        broken("has a segment with more file bytes than memory");
      const uint32_t entry = image.entry & ~1u;
      if (segment.executable && entry >= segment.address &&
          entry - segment.address < segment.memory_size)
        entry_inside = true;
    }
    if (!entry_inside) broken("has its entry outside every executable segment");
    for (const auto& [name, symbol] : image.symbols)
      (void)vp::dump_symbol_problem(image, name, "fuzz.elf", kRamBase, kRamSize);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("fuzz.elf: ", 0) != 0) broken("failed without naming the file");
  }
  return 0;
}
