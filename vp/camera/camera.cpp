#include "camera.h"

namespace vp {

Camera::Camera(sc_core::sc_module_name name, const CameraConfig& config, FrameTable& frames,
               StatsRegistry& stats, Tracer& tracer)
    : sc_module(name),
      timing_(VideoTiming::from(config)),
      pixel_clock_(std::string(this->name()) + ".pixel_clock", config.pixel_clock,
                   to_sc_time(config.start)),
      frames_(frames),
      readout_column_(frames.add_time_column("t_end_ns", true)),
      tracer_(tracer),
      track_(tracer.track(basename(), "frames")) {
  const VideoTiming t = timing_;
  stats.value("camera.frame_rate_fps", [t] { return t.frame_rate(); });
  stats.value("camera.frame_period_ns", [t] {
    return static_cast<double>(t.frame_clocks) * 1e9 / static_cast<double>(t.pixel_clock_hz);
  });
  stats.value("camera.frames", [this] { return frames_read_out_; });
  SC_HAS_PROCESS(Camera);
  SC_THREAD(run);
}

void Camera::run() {
  for (uint64_t n = 0;; ++n) {
    const sc_core::sc_time start = pixel_time(n, 0, 0);
    wait(start - sc_core::sc_time_stamp());
    frames_.start(n, start);
    frame_started.notify(sc_core::SC_ZERO_TIME);

    const sc_core::sc_time end = pixel_clock_.edge(timing_.readout_end_edge(n));
    wait(end - sc_core::sc_time_stamp());
    ++frames_read_out_;
    tracer_.complete(TraceCategory::Camera, track_, "frame " + std::to_string(n), start, end,
                     {{"frame", n}, {"lines", timing_.height}});
    frame_read_out.notify(sc_core::SC_ZERO_TIME);
    frames_.set_time(n, readout_column_, end);
  }
}

}  // namespace vp
