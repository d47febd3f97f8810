// Instructions in a translated block, the way the CPU model counts them: ARM
// instructions are 4 bytes; Thumb ones are 2, or 4 when the first halfword
// starts 0b11101, 0b11110 or 0b11111. One function, so the ISS benchmark
// counts standalone unicorn exactly as the platform does.
#pragma once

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

}  // namespace vp
