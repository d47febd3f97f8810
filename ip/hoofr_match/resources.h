// The HOOFR matcher's resources (vp/fpga/fpga.h). Memory by arithmetic:
// the staging buffer (queries' and candidates' descriptors). Logic, ours:
// a lane compares two 256-bit descriptors (XOR, popcount, best and second
// best), which is two of the correlator's 128-bit LUT-6 cores (493.2 LUTs,
// 342.5 FFs each, seed 001's synthesis: XOR, popcount, minimum and its
// position); the AXI master and the register slave. fmax, ours: the LUT-6
// popcount's 160.436 MHz (the same first stage, two stages for 256 bits).
#pragma once

#include "ip/correlator/resources.h"
#include "ip/hoofr_match/config.h"
#include "vp/fpga/blocks.h"

namespace hoofr_match {

inline vp::IpEstimate estimate(const vp::HoofrMatchConfig& c) {
  using namespace vp::fpga;
  vp::IpEstimate e;
  e.ip = "hoofr_match";
  e.add("lanes", correlator::core_resources("lut6") * (2.0 * static_cast<double>(c.lanes)));
  e.add("staging", {0, 0, buffer_bram18(c.staging.bytes), 0});
  e.add("master", kAxiMaster);
  e.add("registers", kAxiLiteSlave);
  e.fmax_hz = 160.436e6;
  e.fmax_basis = "ours: the LUT-6 popcount's synthesis";
  e.clock_hz = static_cast<double>(c.clock.hz);
  e.clock_key = "ips.hoofr_match.clock";
  return e;
}

}  // namespace hoofr_match
