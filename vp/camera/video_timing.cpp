#include "video_timing.h"

#include <cmath>

namespace vp {

VideoTiming VideoTiming::from(const CameraConfig& c) {
  VideoTiming t{c.width, c.height, c.h_total, c.v_total, c.pclk_hz.hz, c.h_total * c.v_total};
  if (c.fps > 0) {
    // A set frame rate stretches the vertical blanking to the nearest whole
    // pixel clock; validation guarantees it is not shorter than the timing.
    t.frame_clocks = static_cast<uint64_t>(
        std::llround(static_cast<long double>(c.pclk_hz.hz) / static_cast<long double>(c.fps)));
  }
  return t;
}

}  // namespace vp
