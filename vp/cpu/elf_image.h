// Loading a firmware ELF: an ELF32, little-endian, ARM executable whose
// loadable segments all fall inside the RAM the processor sees. Anything
// else is an error naming the file and what is wrong, before simulating.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vp {

struct ElfSegment {
  uint32_t address;            // physical = virtual (no MMU at reset)
  std::vector<uint8_t> bytes;  // file contents; memory_size - bytes.size() is zero-filled
  uint32_t memory_size;
  bool executable;
};

struct ElfImage {
  uint32_t entry;  // bit 0 set: Thumb entry
  std::vector<ElfSegment> segments;
};

// Throws std::runtime_error("PATH: what is wrong").
ElfImage load_elf(const std::string& path, uint64_t ram_base, uint64_t ram_size);

}  // namespace vp
