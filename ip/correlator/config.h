// The BRIEF correlator IP (scenario section ips.correlator).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

// The BRIEF correlator IP (ip/correlator): N cores on the camera's stream.
struct CorrelatorConfig {
  bool enabled = false;
  uint64_t n = 20;                // correlator cores
  std::string popcount = "lut6";  // adder_tree | lut6 | bram: pipeline depth and fmax
  bool scheduler = false;         // a core serves several windows that share no row
  bool allow_overclock = false;   // a pixel clock above fmax: a warning, not an error
};

namespace config {
void bind(Binder& b, CorrelatorConfig& c);
}  // namespace config

}  // namespace vp
