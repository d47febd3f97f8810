// The AXI interconnect (scenario section platform.bus).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

// A port of the AXI interconnect where one master attaches. Zynq-7020
// defaults: HP0-HP3 are 64-bit at 150 MHz into DDR ports hp01 / hp23; GP0
// is 32-bit at 100 MHz through the central interconnect (DDR port other);
// cpu is the L2 cache's 64-bit master at CPU_2x (333 MHz) into DDR port cpu.
struct BusPortConfig {
  std::string name;
  Frequency clock{150000000};
  uint64_t width_bits = 64;
  std::string ddr_port = "hp01";
  uint64_t read_outstanding = 8;
  uint64_t write_outstanding = 8;
  uint64_t request_latency_cycles = 1;   // one register slice towards the DDR
  uint64_t response_latency_cycles = 1;  // one register slice back
  uint64_t priority = 0;                 // fixed_priority: higher wins
};

struct BusConfig {
  // The switch in front of the DDR ports runs in Zynq's DDR_2x domain: 2/3
  // of DDR_3x (533.333 MHz) for DDR3-1066.
  Frequency clock{355555555};
  std::string arbitration = "round_robin";
  uint64_t max_burst_beats = 16;  // AXI3
  std::vector<BusPortConfig> ports{
      {"hp0", Frequency{150000000}, 64, "hp01", 8, 8, 1, 1, 0},
      {"hp1", Frequency{150000000}, 64, "hp01", 8, 8, 1, 1, 0},
      {"hp2", Frequency{150000000}, 64, "hp23", 8, 8, 1, 1, 0},
      {"hp3", Frequency{150000000}, 64, "hp23", 8, 8, 1, 1, 0},
      {"gp0", Frequency{100000000}, 32, "other", 8, 8, 1, 1, 0},
      {"cpu", Frequency{333333333}, 64, "cpu", 8, 8, 1, 1, 0},
  };
};

namespace config {
void bind(Binder& b, BusPortConfig& c);
void bind(Binder& b, BusConfig& c);
}  // namespace config

}  // namespace vp
