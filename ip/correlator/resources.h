// The correlator's resources (vp/fpga/fpga.h). The cores are seed 001's
// synthesis (ALGORITHMS.md, Zynq-7020): 20 LUT-6 correlators use 9,864
// LUTs and 6,850 FFs, so one is 493.2 LUTs and 342.5 FFs ("20 correlators
// do not lower fmax": they replicate, with no shared logic measured apart).
// The LUT-6 popcount has ~20 % fewer LUTs than the adder tree, so an adder
// tree core is 493.2 / 0.8 = 616.5 LUTs; the BRAM popcount ~50 % fewer than
// the adder tree, 308.25 LUTs, and its first stage's 8 dual-port BRAMs (8-bit
// address, 4-bit data: 1 Kb each, a BRAM18 each). FFs: the same in every
// variant (ours: the table gives the LUT-6 figure only). Beside the cores,
// the descriptor of every pixel: 8 line buffers, the 9 x 9 window's
// registers, 128 comparators and the descriptor register; the register slave.
#pragma once

#include <string>

#include "ip/correlator/config.h"
#include "ip/correlator/popcount.h"
#include "vp/fpga/blocks.h"

namespace correlator {

inline vp::FpgaResources core_resources(const std::string& popcount) {
  const double lut6_luts = 9864.0 / 20, ffs = 6850.0 / 20;
  if (popcount == "adder_tree") return {lut6_luts / 0.8, ffs, 0, 0};
  if (popcount == "bram") return {lut6_luts / 0.8 * 0.5, ffs, 8, 0};
  return {lut6_luts, ffs, 0, 0};  // lut6
}

inline vp::IpEstimate estimate(const vp::CorrelatorConfig& c, uint64_t width, double pclk_hz) {
  using namespace vp::fpga;
  vp::IpEstimate e;
  e.ip = "correlator";
  e.add("cores", core_resources(c.popcount) * static_cast<double>(c.n));
  e.add("descriptor",
        {128 * kLutsPerByteCompare, 9 * 9 * 8 + 128, 8 * line_buffer_bram18(width), 0});
  e.add("registers", kAxiLiteSlave);
  const PopcountVariant* v = popcount_variant(c.popcount);
  e.fmax_hz = v ? v->fmax_hz : 0;
  e.fmax_basis = std::string("the ") + c.popcount + " popcount's synthesis";
  e.clock_hz = pclk_hz;
  e.clock_key = "camera.pclk_hz";
  e.own_fmax_check = true;  // with ips.correlator.allow_overclock (config.cpp)
  return e;
}

}  // namespace correlator
