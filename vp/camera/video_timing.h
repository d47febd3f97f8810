// Video timing of a camera: where every pixel of every frame falls in time.
// Layout of a frame (documented in vp/camera/README.md): lines 0..height-1
// are active, then the vertical blanking lines; within a line, pixels
// 0..width-1 are active, then the horizontal blanking. Pixel i of line y of
// frame n is clocked out at pixel-clock edge n*frame_clocks + y*h_total + i
// counted from camera.start.
#pragma once

#include <cstdint>

#include "vp/camera/camera_config.h"

namespace vp {

struct VideoTiming {
  uint64_t width, height, h_total, v_total;
  uint64_t pixel_clock_hz;
  uint64_t frame_clocks;  // pixel clocks from one frame's first pixel to the next's

  static VideoTiming from(const CameraConfig& c);

  // Pixel-clock edge (from the camera's start) of pixel (x, y) of frame n.
  uint64_t pixel_edge(uint64_t frame, uint64_t y, uint64_t x) const {
    return frame * frame_clocks + y * h_total + x;
  }
  // Edge at which the last active pixel of frame n has been clocked out.
  uint64_t readout_end_edge(uint64_t frame) const { return pixel_edge(frame, height - 1, width); }
  double frame_rate() const {
    return static_cast<double>(pixel_clock_hz) / static_cast<double>(frame_clocks);
  }
};

}  // namespace vp
