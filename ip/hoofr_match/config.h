// The HOOFR matcher IP (scenario section ips.hoofr_match).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <string>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

// The HOOFR matcher IP (ip/hoofr_match): memory to memory over its AXI
// master; lanes compare one 256-bit descriptor pair each per clock.
struct HoofrMatchConfig {
  bool enabled = false;
  std::string port = "hp3";    // the bus port its AXI master drives
  Frequency clock{150000000};  // the PL clock of the lanes and the master
  uint64_t lanes = 4;          // seed 000's four matching kernels
  ByteSize staging{65536};     // on-chip descriptors of a pass: queries and candidates
  uint64_t max_burst_beats = 16;
  uint64_t outstanding = 8;
  uint64_t query_setup_cycles = 1;  // per query: its descriptor into the lane, its cells' ranges
  uint64_t pipeline_depth = 4;      // XOR 1, popcount 2, compare with best and second 1
};

// The staging a command needs at the extractor's fullest cell row: that
// row's queries and the three rows of their candidates, 32 bytes each.
uint64_t hoofr_match_worst_row_bytes(uint64_t cells_x, uint64_t per_cell);

namespace config {
void bind(Binder& b, HoofrMatchConfig& c);
}  // namespace config

}  // namespace vp
