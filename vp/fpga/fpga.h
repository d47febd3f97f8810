// FPGA resource and fmax estimates of the PL's IPs, and whether they fit
// the chosen Zynq-7000 device (scenario section platform.fpga).
//
// Each IP's figures come from a per-block model in its folder
// (ip/NAME/resources.h) whose parameters are documented there: line
// buffers and FIFOs become BRAM18s by width and depth (7-series block RAM:
// 18 Kb as 2K x 9 or 512 x 36), the correlator's cores come from seed
// 001's synthesis table (ALGORITHMS.md), the rest from per-unit LUT and FF
// counts marked as ours. Device totals: Xilinx DS190 (Zynq-7000 SoC Data
// Sheet: Overview), table 1. No SystemC here: the scenario layer checks fit
// and fmax before anything is built.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vp/config/binder.h"

namespace vp {

struct Scenario;

struct FpgaConfig {
  std::string device = "xc7z020";  // the ZedBoard's
  bool allow_overfit = false;      // a configuration that does not fit: a warning, not an error
};

struct FpgaResources {
  double lut = 0, ff = 0, bram18 = 0, dsp = 0;
  FpgaResources& operator+=(const FpgaResources& o) {
    lut += o.lut;
    ff += o.ff;
    bram18 += o.bram18;
    dsp += o.dsp;
    return *this;
  }
  FpgaResources operator*(double n) const { return {lut * n, ff * n, bram18 * n, dsp * n}; }
};

struct FpgaDevice {
  const char* name;
  uint64_t lut, ff, bram18, dsp;
};
inline constexpr FpgaDevice kFpgaDevices[] = {
    // DS190 table 1: LUTs, flip-flops, block RAM (36 Kb blocks x 2 = 18 Kb), DSP48E1 slices.
    {"xc7z007s", 14400, 28800, 100, 66},    {"xc7z010", 17600, 35200, 120, 80},
    {"xc7z012s", 34400, 68800, 144, 120},   {"xc7z014s", 40600, 81200, 214, 170},
    {"xc7z015", 46200, 92400, 190, 160},    {"xc7z020", 53200, 106400, 280, 220},
    {"xc7z030", 78600, 157200, 530, 400},   {"xc7z035", 171900, 343800, 1000, 900},
    {"xc7z045", 218600, 437200, 1090, 900}, {"xc7z100", 277400, 554800, 1510, 2020},
};
const FpgaDevice* fpga_device(const std::string& name);
std::vector<std::string> fpga_device_names();

// One IP's estimate: its total, its parts (name, resources), the fastest
// clock its slowest path allows and the clock it runs at (with its key).
struct IpEstimate {
  std::string ip;
  FpgaResources total;  // the parts' sum
  std::vector<std::pair<std::string, FpgaResources>> parts;
  void add(std::string part, const FpgaResources& r) {
    parts.emplace_back(std::move(part), r);
    total += r;
  }
  double fmax_hz = 0;
  double clock_hz = 0;
  std::string clock_key;
  std::string fmax_basis;       // where fmax comes from
  bool own_fmax_check = false;  // its scenario section checks its clock itself
};

// Every enabled vision IP's estimate, in the component list's order.
std::vector<IpEstimate> estimate_ips(const Scenario& s);
// The whole-number figures reported and compared: each resource rounded up.
uint64_t whole(double v);
// Empty if `ips` fit `device`; else what does not, with both figures and
// each IP's share ("the enabled IPs need 19,728 LUTs (correlator 19,728)
// of the xc7z010's 17,600").
std::string fpga_overfit(const std::vector<IpEstimate>& ips, const FpgaDevice& device);

namespace config {
void bind(Binder& b, FpgaConfig& c);
}  // namespace config

}  // namespace vp
