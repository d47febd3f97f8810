// The FAST + BRIEF extractor's resources (vp/fpga/fpga.h). Memory by
// arithmetic: the 9 x 9 window's 8 line buffers (ALGORITHMS.md), two lines
// of scores for the 3 x 3 non-maximum suppression, the output FIFO. Logic,
// ours (vp/fpga/blocks.h's units): FAST's 16 x 2 comparisons against v + t
// and v - t and its 2 x 16 arc detectors (9 contiguous of 16: a 9-input AND,
// 2 LUTs each); the score (OpenCV's: the largest threshold still a corner)
// as 16 arcs x 2 directions x 8 pairwise minima of 8 bits (a comparator and
// a multiplexer each) and a 32-way maximum, registered at each of its 4
// levels; NMS's 8 comparisons; BRIEF's 128 comparators. fmax, ours: the
// correlator's adder tree (150.921 MHz): both are carry-chain comparisons
// pipelined one per stage.
#pragma once

#include "ip/fast_brief/config.h"
#include "vp/fpga/blocks.h"

namespace fast_brief {

inline vp::IpEstimate estimate(const vp::FastBriefConfig& c, uint64_t width, double pclk_hz) {
  using namespace vp::fpga;
  vp::IpEstimate e;
  e.ip = "fast_brief";
  e.add("window", {0, 9 * 9 * 8, 8 * line_buffer_bram18(width), 0});
  e.add("fast", kFastSegmentTest);
  e.add("score", {32 * 8 * (kLutsPerByteCompare + kLutsPerByteMux) +
                      31 * (kLutsPerByteCompare + kLutsPerByteMux),
                  32 * 8 * 4, 0, 0});
  e.add("nms", {8 * kLutsPerByteCompare, 3 * 3 * 8, 2 * line_buffer_bram18(width), 0});
  e.add("brief", {128 * kLutsPerByteCompare, 128, 0, 0});
  e.add("fifo", {0, 0, buffer_bram18(c.fifo.bytes), 0});
  e.add("registers", kAxiLiteSlave);
  e.fmax_hz = 150.921e6;
  e.fmax_basis = "ours: the correlator's adder tree, carry-chain comparisons one a stage";
  e.clock_hz = pclk_hz;
  e.clock_key = "camera.pclk_hz";
  return e;
}

}  // namespace fast_brief
