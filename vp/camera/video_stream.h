// The camera's output streams, in the spirit of AXI4-Stream video: beats of
// active pixels with start-of-frame (tuser) and end-of-line (tlast) marks.
// The grey stream has a byte per pixel; an RGB-D camera's depth stream
// (16 bits per pixel, little-endian, 5000 per metre) has the same timing.
// In line mode a beat is a whole active line, in pixel mode one pixel; a beat
// is delivered at the time of its first pixel and carries the exact time of
// every pixel in it, so consumers see identical data and times in both modes.
#pragma once

#include <cstdint>
#include <systemc>

#include "vp/kernel/clock.h"

namespace vp {

struct VideoBeat {
  uint64_t frame = 0;
  uint32_t line = 0;                // y
  uint32_t first_pixel = 0;         // x of pixels[0]
  uint32_t count = 0;               // pixels
  uint32_t bytes_per_pixel = 1;     // 1: the 8-bit grey stream; 2: the 16-bit depth stream
  const uint8_t* pixels = nullptr;  // count x bytes_per_pixel bytes, valid during the call
  bool start_of_frame = false;      // pixels[0] is pixel (0, 0)
  bool end_of_line = false;         // the beat ends with the line's last active pixel
  const ClockDomain* pixel_clock = nullptr;
  uint64_t first_edge = 0;  // pixel-clock edge of pixels[0]

  sc_core::sc_time pixel_time(uint32_t i) const { return pixel_clock->edge(first_edge + i); }
};

class VideoSink {
 public:
  virtual ~VideoSink() = default;
  // Called from the camera's thread at the time of beat.pixel_time(0).
  virtual void on_video(const VideoBeat& beat) = 0;
};

}  // namespace vp
