// The HOOFR extractor's resources (vp/fpga/fpga.h). Memory by arithmetic:
// FAST's 7 x 7 window (6 line buffers); the integral image the retina's
// box means read, 2 x (20 + 10) + 1 = 61 lines of 32-bit sums (the outer
// ring's radius 20 plus its sigma 10 each side); the keypoint record buffer.
// Logic, ours (vp/fpga/blocks.h's units): FAST as in fast_brief (no score);
// the 7 x 7 Hessian's three integer kernels as 48 additions of 16 bits each
// and Dxx * Dyy - Dxy^2 on 2 DSP48s; 49 box means from 4 integral lookups
// (3 additions of 32 bits) and a multiplication by the box's reciprocal (a
// DSP48 each); 256 comparisons of 16-bit means. fmax, ours: 150.921 MHz, as
// fast_brief (the adders are registered a level each).
#pragma once

#include "ip/hoofr_extract/config.h"
#include "vp/fpga/blocks.h"

namespace hoofr_extract {

inline vp::IpEstimate estimate(const vp::HoofrExtractConfig& c, uint64_t width, double pclk_hz) {
  using namespace vp::fpga;
  vp::IpEstimate e;
  e.ip = "hoofr_extract";
  e.add("window", {0, 7 * 7 * 8, 6 * line_buffer_bram18(width), 0});
  e.add("fast", kFastSegmentTest);
  e.add("hessian", {3 * 48 * 16 * kLutsPerAdderBit, 3 * 48 * 16, 0, 2});
  e.add("integral", {32 * kLutsPerAdderBit, 32, 61 * buffer_bram18(width * 4), 0});
  e.add("retina", {49 * 3 * 32 * kLutsPerAdderBit, 49 * 16, 0, 49});
  e.add("descriptor", {256 * 2 * kLutsPerByteCompare, 256, 0, 0});
  e.add("records", {0, 0, buffer_bram18(c.record_buffer.bytes), 0});
  e.add("registers", kAxiLiteSlave);
  e.fmax_hz = 150.921e6;
  e.fmax_basis = "ours: as fast_brief, one registered adder level a stage";
  e.clock_hz = pclk_hz;
  e.clock_key = "camera.pclk_hz";
  return e;
}

}  // namespace hoofr_extract
