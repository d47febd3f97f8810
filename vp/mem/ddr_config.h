// The DDR: its controller model, timing, ports and preloads (scenario section platform.ddr).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vp/config/binder.h"
#include "vp/config/units.h"
#include "vp/mem/ddr3_timing.h"

namespace vp {

struct MemoryPreload {
  std::string file;
  uint64_t address = 0;
};

// A port of the DDR controller, with its own request queue. Zynq-7020: port
// 0 serves the CPU (L2), 1 the HP0/HP1 pair, 2 the HP2/HP3 pair, 3 the
// central interconnect (GP ports, DMA).
struct DdrPortConfig {
  std::string name;
  uint64_t queue_depth = 8;
  uint64_t priority = 0;  // fixed_priority: higher wins
};

// DDR timing defaults are those of a DDR3-1066 7-7-7 part (tCK 1.875 ns) on the
// Zynq-7020's 32-bit interface; see vp/mem/README.md for their derivation.
struct DdrConfig {
  std::string model = "ddr3";
  uint64_t base = 0x00000000;
  ByteSize size{512ull << 20};
  Frequency clock{533333333};
  uint64_t width_bits = 32;
  uint64_t transfers_per_clock = 2;
  // fixed_latency model
  uint64_t read_latency_cycles = 14;   // tRCD + CL = 7 + 7
  uint64_t write_latency_cycles = 13;  // tRCD + CWL = 7 + 6
  // ddr3 model
  Ddr3Params timing;
  std::vector<DdrPortConfig> ports{{"cpu", 8, 0}, {"hp01", 8, 0}, {"hp23", 8, 0}, {"other", 8, 0}};
  std::string port_arbitration = "round_robin";
  std::string scheduler = "fr_fcfs";
  bool qos_first = true;  // the scheduler serves higher AxQOS first, then its policy
  uint64_t queue_depth = 16;
  std::vector<MemoryPreload> preload;
};

namespace config {
void bind(Binder& b, Ddr3Params& c);
void bind(Binder& b, MemoryPreload& c);
void bind(Binder& b, DdrPortConfig& c);
void bind(Binder& b, DdrConfig& c);
}  // namespace config

}  // namespace vp
