#include "fpga.h"

#include <cmath>

#include "vp/scenario/components.h"
#include "vp/scenario/scenario.h"

namespace vp {

const FpgaDevice* fpga_device(const std::string& name) {
  for (const FpgaDevice& d : kFpgaDevices)
    if (name == d.name) return &d;
  return nullptr;
}

std::vector<std::string> fpga_device_names() {
  std::vector<std::string> names;
  for (const FpgaDevice& d : kFpgaDevices) names.emplace_back(d.name);
  return names;
}

uint64_t whole(double v) {
  // Rounded up, after removing the binary fractions sums of exact decimal
  // figures leave behind (20 x 493.2 is 9,864, not 9,864.000000000002).
  return static_cast<uint64_t>(std::ceil(v - 1e-6));
}

std::vector<IpEstimate> estimate_ips(const Scenario& s) {
  std::vector<IpEstimate> out;
  for (const ComponentSection& c : component_sections()) {
    const config::ComponentConfig* config = s.devices.find(c.name);
    if (c.estimate && config && config->enabled()) out.push_back(c.estimate(s, *config));
  }
  return out;
}

namespace {
std::string grouped(uint64_t v) {
  std::string digits = std::to_string(v), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out.push_back(',');
    out.push_back(digits[i]);
  }
  return out;
}
}  // namespace

std::string fpga_overfit(const std::vector<IpEstimate>& ips, const FpgaDevice& device) {
  struct Kind {
    const char* name;
    double FpgaResources::*field;
    uint64_t available;
  };
  const Kind kinds[] = {{"LUTs", &FpgaResources::lut, device.lut},
                        {"FFs", &FpgaResources::ff, device.ff},
                        {"BRAM18s", &FpgaResources::bram18, device.bram18},
                        {"DSP48s", &FpgaResources::dsp, device.dsp}};
  std::string out;
  for (const Kind& k : kinds) {
    double used = 0;
    std::string shares;
    for (const IpEstimate& e : ips) {
      used += e.total.*k.field;
      if (e.total.*k.field > 0)
        shares += (shares.empty() ? "" : ", ") + e.ip + " " + grouped(whole(e.total.*k.field));
    }
    if (whole(used) <= k.available) continue;
    out += std::string(out.empty() ? "" : "; ") + "the enabled IPs need " + grouped(whole(used)) +
           " " + k.name + " (" + shares + ") of the " + device.name + "'s " + grouped(k.available);
  }
  if (!out.empty()) out += "; platform.fpga.allow_overfit makes it a warning";
  return out;
}

namespace config {
void bind(Binder& b, FpgaConfig& c) {
  b.value(choice("device", c.device, fpga_device_names(),
                 "the Zynq-7000 device whose programmable logic holds the IPs (DS190's LUTs, "
                 "FFs, BRAMs, DSPs): the enabled IPs' estimates must fit it"));
  b.value(field("allow_overfit", c.allow_overfit,
                "IPs that do not fit the device are a warning instead of an error"));
}
}  // namespace config

}  // namespace vp
