#include "trace_categories.h"

namespace vp {

const std::vector<TraceCategoryName>& trace_category_names() {
  static const std::vector<TraceCategoryName> names = {
      {TraceCategory::Bus, "bus", "each bus transaction as a slice on its master's track"},
      {TraceCategory::Memory, "mem", "memory bandwidth and utilisation counters"},
      {TraceCategory::Camera, "camera", "frame readout slices on the camera track"},
      {TraceCategory::Frames, "frames", "per-frame slices from first pixel to done"},
      {TraceCategory::Firmware, "fw", "firmware phases from trace markers, on the CPU track"},
      {TraceCategory::Ip, "ip",
       "vision IPs: a slice per frame from its first pixel to its results in memory"},
      {TraceCategory::Irq, "irq", "an instant on the GIC's track per interrupt input raised"},
  };
  return names;
}

std::vector<std::string> trace_category_choices() {
  std::vector<std::string> out{"all"};
  for (const auto& n : trace_category_names()) out.emplace_back(n.name);
  return out;
}

uint32_t trace_category_mask(const std::vector<std::string>& names) {
  uint32_t mask = 0;
  for (const auto& name : names) {
    for (const auto& n : trace_category_names()) {
      if (name == "all" || name == n.name) mask |= static_cast<uint32_t>(n.category);
    }
  }
  return mask;
}

}  // namespace vp
