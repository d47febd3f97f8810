// The AXI DMA (scenario section platform.dma).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

// The AXI DMA: MM2S and S2MM channels, their streams looped back until IPs use them.
struct DmaConfig {
  bool enabled = false;
  std::string port = "hp2";    // the bus port its AXI master drives
  Frequency clock{100000000};  // FCLK_CLK0: the stream and its timers
  uint64_t stream_bytes = 4;   // AXI4-Stream tdata width (32 bits)
  uint64_t max_burst_beats = 16;
  uint64_t outstanding = 4;
  ByteSize loopback_fifo{4096};  // MM2S -> S2MM stream FIFO
  bool scatter_gather = true;    // C_INCLUDE_SG: descriptors; false: simple mode
};

namespace config {
void bind(Binder& b, DmaConfig& c);
}  // namespace config

}  // namespace vp
