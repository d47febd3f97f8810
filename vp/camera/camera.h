// The camera: a pixel-clock source that produces frames at the times its
// video timing gives. Each frame's start (its first active pixel) and
// readout end (its last active pixel clocked out) go to the frame table;
// `frame_started` / `frame_read_out` events let consumers follow it.
#pragma once

#include <systemc>

#include "video_timing.h"
#include "vp/config/scenario.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/top/frame_table.h"

namespace vp {

class Camera : public sc_core::sc_module {
 public:
  sc_core::sc_event frame_started;
  sc_core::sc_event frame_read_out;

  Camera(sc_core::sc_module_name name, const CameraConfig& config, FrameTable& frames,
         StatsRegistry& stats, Tracer& tracer);

  const VideoTiming& timing() const { return timing_; }
  // Time of pixel (x, y) of frame n.
  sc_core::sc_time pixel_time(uint64_t frame, uint64_t y, uint64_t x) const {
    return pixel_clock_.edge(timing_.pixel_edge(frame, y, x));
  }
  uint64_t frames_read_out() const { return frames_read_out_; }

 private:
  void run();

  VideoTiming timing_;
  ClockDomain pixel_clock_;
  FrameTable& frames_;
  int readout_column_;
  uint64_t frames_read_out_ = 0;
  Tracer& tracer_;
  TraceTrack track_;
};

}  // namespace vp
