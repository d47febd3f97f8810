// The line-statistics IP's scenario section (ips.line_stats).
#pragma once

#include <cstdint>
#include <string>

#include "vp/config/binder.h"

namespace vp {

struct LineStatsConfig {
  bool enabled = false;
  std::string port = "hp1";       // the bus port its AXI master drives
  uint64_t base = 0x10000000;     // BASE's reset value: the ring in DDR
  uint64_t ring = 2;              // frames in the ring
  uint64_t pipeline_latency = 4;  // pixel clocks from a line's last pixel to its record's write
  uint64_t outstanding = 4;       // writes in flight at most
};

}  // namespace vp

namespace vp::config {
void bind(Binder& b, LineStatsConfig& c);
}  // namespace vp::config
