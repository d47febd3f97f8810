// Building blocks of the IPs' resource estimates (vp/fpga/fpga.h), 7-series
// fabric: a slice's LUT6 can be two LUT5s sharing inputs, CARRY4 chains,
// 18 Kb block RAMs. Counts marked "ours" are our own per-unit estimates of
// what Vivado maps a block to, for the blocks the papers give no synthesis
// figures for; each is a named constant so a reader can argue with it.
#pragma once

#include <cmath>
#include <cstdint>

#include "fpga.h"

namespace vp::fpga {

// A line buffer of `width` 8-bit pixels: BRAM18s as 2K x 9.
inline double line_buffer_bram18(uint64_t width) {
  return std::ceil(static_cast<double>(width) / 2048.0);
}
// `bytes` of storage 32 bits wide (a FIFO, a record buffer): BRAM18s as 512 x 36.
inline double buffer_bram18(uint64_t bytes) {
  return std::ceil(static_cast<double>(bytes) / 2048.0);
}

// Ours: an 8-bit magnitude comparator, two bits a LUT6 into a CARRY4.
inline constexpr double kLutsPerByteCompare = 4;
// Ours: an 8-bit 2:1 multiplexer, two bits a LUT6 (O5 and O6).
inline constexpr double kLutsPerByteMux = 4;
// Ours: an n-bit adder, a LUT a bit on the carry chain.
inline constexpr double kLutsPerAdderBit = 1;
// Ours: FAST-9/16's segment test on a 7 x 7 window: 16 circle pixels x 2
// comparisons (above v + t, below v - t) and 2 x 16 arc detectors (9
// contiguous of 16: a 9-input AND, 2 LUTs each), its 32 results registered.
inline constexpr FpgaResources kFastSegmentTest{32 * kLutsPerByteCompare + 32 * 2, 32, 0, 0};
// Ours: the AXI4-Lite register slave Vivado's IP packager generates for a
// few dozen registers, with its read multiplexer.
inline constexpr FpgaResources kAxiLiteSlave{150, 200, 0, 0};
// Ours: an AXI4 master's address and data channels (burst counters, a
// 64-bit write path), as a small DMA engine has them.
inline constexpr FpgaResources kAxiMaster{400, 500, 0, 0};

}  // namespace vp::fpga
