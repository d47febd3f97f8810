// The FAST + BRIEF extractor IP (scenario section ips.fast_brief).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

// The FAST + BRIEF extractor IP (ip/fast_brief): the reset values of its
// registers (threshold, nms, max_features) and its hardware parameters. It
// takes the camera's stream and sends its feature records into the AXI DMA's
// S2MM channel.
struct FastBriefConfig {
  bool enabled = false;
  uint64_t threshold = 20;
  bool nms = true;
  uint64_t max_features = 1000;
  uint64_t pipeline_latency = 12;  // pixel clocks from the decision pixel to the record
  ByteSize fifo{2048};             // output FIFO: 512 x 32-bit, one BRAM18
};

namespace config {
void bind(Binder& b, FastBriefConfig& c);
}  // namespace config

}  // namespace vp
