// The HOOFR extractor IP (scenario section ips.hoofr_extract).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

// The HOOFR extractor IP (ip/hoofr_extract): its generics (the cell grid and
// the per-cell buffer), the reset values of its registers (threshold, top_k,
// max_keypoints) and its timing. It takes the camera's stream and sends its
// keypoint records into the AXI DMA's S2MM channel.
struct HoofrExtractConfig {
  bool enabled = false;
  uint64_t threshold = 7;  // seed 000's FAST threshold
  uint64_t cells_x = 24, cells_y = 14;
  uint64_t border = 31;
  uint64_t per_cell = 10;  // corners a cell keeps (its slots in the keypoint buffer)
  uint64_t top_k = 10;     // keypoints a cell keeps by response (10: every candidate)
  uint64_t max_keypoints = 3360;
  uint64_t pipeline_latency = 17;  // pixel clocks from a cell row's last decision to its records
  ByteSize record_buffer{24576};   // two cell rows of records: 6 BRAM36
};

namespace config {
void bind(Binder& b, HoofrExtractConfig& c);
}  // namespace config

}  // namespace vp
