// Loading a firmware ELF: an ELF32, little-endian, ARM executable whose
// loadable segments all fall inside the RAM the processor sees. Anything
// else is an error naming the file and what is wrong, before simulating.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vp {

struct ElfSegment {
  uint32_t address;            // physical = virtual (no MMU at reset)
  std::vector<uint8_t> bytes;  // file contents; memory_size - bytes.size() is zero-filled
  uint32_t memory_size;
  bool executable;
};

// A data object or function from the symbol table (for memory dumps and,
// later, a debugger). Thumb functions have bit 0 of `address` cleared.
struct ElfSymbol {
  uint32_t address;
  uint32_t size;
  bool function;
};

struct ElfImage {
  uint32_t entry;  // bit 0 set: Thumb entry
  std::vector<ElfSegment> segments;
  std::map<std::string, ElfSymbol> symbols;  // empty for a stripped file
  // The platform the firmware needs (section kNeedsSection, sw/bsp/needs.h):
  // "DEVICE" or "DEVICE STAGE=hw|sw", one per record.
  std::vector<std::string> needs;
};

// The firmware's records of what it needs of the platform: a non-loaded
// section of NUL-terminated strings, read by the validator before simulating.
inline constexpr const char* kNeedsSection = ".slamvp.needs";
// A record of that section that declares, rather than needs: the firmware
// reports its poses (SLAMVP_REPORTS_POSES).
inline constexpr const char* kReportsPoses = "+poses";
// ... and that the firmware sends the frame store's frames through the
// VDMA's read channel (SLAMVP_SENDS_STORED_FRAMES): camera.delivery: memory
// needs one, since nothing else sends them.
inline constexpr const char* kSendsStoredFrames = "+frame_store";

// Throws std::runtime_error("PATH: what is wrong").
ElfImage load_elf(const std::string& path, uint64_t ram_base, uint64_t ram_size);
// The same for the file's bytes, `path` naming it in errors.
ElfImage parse_elf(const std::string& file, const std::string& path, uint64_t ram_base,
                   uint64_t ram_size);

// Why `symbol` cannot be dumped from RAM [ram_base, ram_base + ram_size)
// (missing, a function, no size, outside the RAM); "" when it can.
std::string dump_symbol_problem(const ElfImage& image, const std::string& symbol,
                                const std::string& path, uint64_t ram_base, uint64_t ram_size);

}  // namespace vp
