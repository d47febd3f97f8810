// Instructions in a translated block, the way the CPU model counts them: ARM
// instructions are 4 bytes; Thumb ones are 2, or 4 when the first halfword
// starts 0b11101, 0b11110 or 0b11111. One function, so the ISS benchmark
// counts standalone unicorn exactly as the platform does.
#pragma once

#include <array>
#include <cstdint>

namespace vp {

inline uint64_t block_instructions(const uint8_t* code, uint32_t size, bool thumb) {
  if (!thumb) return size / 4;
  uint64_t count = 0;
  for (uint32_t i = 0; i + 1 < size; ++count) {
    const uint16_t halfword = static_cast<uint16_t>(code[i] | (code[i + 1] << 8));
    i += (halfword >> 11) >= 0x1D ? 4 : 2;
  }
  return count;
}

// The instruction set (ARM or Thumb) of each translated block, remembered by
// its address and size, so a block hook reads CPSR (a call into unicorn that
// costs as much as running a short block) only the first time it sees a
// block. A block's state is the state it was translated in, and code at one
// address runs in one state (a compiler's interworking branches never enter
// a function in both): the assumption the CPU model documents. A Thumb
// block's instructions are counted from its bytes each time, so rewritten
// code is counted as it is; an ARM block's count is its size / 4.
class BlockStates {
 public:
  // Instructions in the block at `address` (`size` bytes at `code`);
  // `read_thumb()` gives the CPU's current state when the block is new.
  template <class ReadThumb>
  uint64_t count(const uint8_t* code, uint64_t address, uint32_t size, ReadThumb&& read_thumb,
                 bool* thumb_out = nullptr) {
    Entry& e = entries_[(address >> 1) & (kEntries - 1)];
    if (!e.valid || e.address != address || e.size != size) {
      e.valid = true;
      e.address = address;
      e.size = size;
      e.thumb = read_thumb();
    }
    if (thumb_out) *thumb_out = e.thumb;
    return e.thumb ? block_instructions(code, size, true) : size / 4;
  }

 private:
  struct Entry {
    uint64_t address = 0;
    uint32_t size = 0;
    bool valid = false, thumb = false;
  };
  static constexpr size_t kEntries = 4096;  // direct-mapped by halfword address
  std::array<Entry, kEntries> entries_{};
};

}  // namespace vp
