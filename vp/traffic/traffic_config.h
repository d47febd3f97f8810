// A traffic generator (scenario list traffic).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

struct TrafficConfig {
  std::string name;
  std::string port = "hp0";  // platform.bus.ports name the generator drives
  double read_fraction = 1.0;
  std::string pattern = "sequential";
  uint64_t base = 0x10000000;
  ByteSize size{1ull << 20};
  ByteSize stride{0};
  ByteSize burst_bytes{64};
  double bandwidth_MBps = 0.0;  // 0: back-to-back
  uint64_t outstanding = 1;     // transactions in flight at most
  uint64_t qos = 0;             // AxQOS
  Duration on{0};               // bursty: issue for `on`, then pause for `off`; 0 = always on
  Duration off{0};
  Duration start{0};
  Duration stop{0};  // 0: until the end of the run
};

namespace config {
void bind(Binder& b, TrafficConfig& c);
}  // namespace config

}  // namespace vp
