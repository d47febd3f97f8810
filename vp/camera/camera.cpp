#include "camera.h"

#include <stdexcept>

#include "vp/kernel/report.h"

namespace vp {

Camera::Camera(sc_core::sc_module_name name, const CameraConfig& config,
               std::unique_ptr<ImageSource> source, GroundTruthRecorder& truth, FrameTable& frames,
               StatsRegistry& stats, Tracer& tracer)
    : sc_module(name),
      config_(config),
      timing_(VideoTiming::from(config)),
      pixel_clock_(std::string(this->name()) + ".pixel_clock", config.pclk_hz,
                   to_sc_time(config.start)),
      source_(std::move(source)),
      prefetch_(*source_),
      truth_(truth),
      frames_(frames),
      readout_column_(frames.add_time_column("t_end_ns", true)),
      lines_(stats.counter("camera.lines")),
      tracer_(tracer),
      track_(tracer.track(basename(), "frames")),
      line_track_(tracer.track(basename(), "lines")) {
  const VideoTiming t = timing_;
  stats.value("camera.frame_rate_fps", [t] { return t.frame_rate(); });
  stats.value("camera.frame_period_ns", [t] {
    return static_cast<double>(t.frame_clocks) * 1e9 / static_cast<double>(t.pixel_clock_hz);
  });
  stats.value("camera.frames", [this] { return frames_read_out_; });
  // Frame 0 is fetched while the rest of the platform is built and the
  // firmware loads, so the first frame, too, comes from the prefetch.
  const std::optional<uint64_t> available = source_->count();
  if (config_.enabled && (!available || *available > 0))
    prefetch_.ahead(0, pixel_time(0, 0, 0).to_seconds());
  SC_HAS_PROCESS(Camera);
  SC_THREAD(run);
}

void Camera::deliver(uint64_t frame, uint32_t y, uint32_t x, uint32_t count) {
  VideoBeat beat;
  beat.frame = frame;
  beat.line = y;
  beat.first_pixel = x;
  beat.count = count;
  beat.pixels = image_.ptr<uint8_t>(static_cast<int>(y)) + x;
  beat.start_of_frame = x == 0 && y == 0;
  beat.end_of_line = x + count == timing_.width;
  beat.pixel_clock = &pixel_clock_;
  beat.first_edge = timing_.pixel_edge(frame, y, x);
  for (VideoSink* sink : sinks_) sink->on_video(beat);
  if (depth_sinks_.empty()) return;
  beat.bytes_per_pixel = 2;
  beat.pixels = depth_.ptr<uint8_t>(static_cast<int>(y)) + 2 * x;
  for (VideoSink* sink : depth_sinks_) sink->on_video(beat);
}

void Camera::fill_store(uint64_t frames,
                        const std::function<void(uint64_t, const cv::Mat&)>& store) {
  for (uint64_t n = 0; n < frames; ++n) {
    SourceFrame f;
    try {
      f = prefetch_.frame(n, pixel_time(n, 0, 0).to_seconds());
    } catch (const std::exception& e) {
      report_error("slamvp/camera", "frame " + std::to_string(n) + ": " + e.what());
    }
    if (n + 1 < frames) prefetch_.ahead(n + 1, pixel_time(n + 1, 0, 0).to_seconds());
    truth_.record(n, f);
    store(n, f.grey);
  }
}

void Camera::stream_started(uint64_t frame, const sc_core::sc_time& first_pixel) {
  frames_.start(frame, first_pixel);
  frame_started.notify(sc_core::SC_ZERO_TIME);
}

void Camera::stream_read_out(uint64_t frame, const sc_core::sc_time& last_pixel_out) {
  ++frames_read_out_;
  lines_.add(timing_.height);
  frames_.set_time(frame, readout_column_, last_pixel_out);
  frame_read_out.notify(sc_core::SC_ZERO_TIME);
}

void Camera::run() {
  if (!config_.enabled) return;              // no camera: no frames (and never exhausted)
  if (config_.delivery == "memory") return;  // the VDMA's read channel streams the stored frames
  const std::optional<uint64_t> available = source_->count();
  const bool per_pixel = config_.mode == "pixel";
  const auto width = static_cast<uint32_t>(timing_.width);
  for (uint64_t n = 0; !available || n < *available; ++n) {
    const sc_core::sc_time start = pixel_time(n, 0, 0);
    wait(start - sc_core::sc_time_stamp());
    SourceFrame f;
    try {
      f = prefetch_.frame(n, start.to_seconds());
    } catch (const std::exception& e) {
      report_error("slamvp/camera", "frame " + std::to_string(n) + ": " + e.what());
    }
    if (!available || n + 1 < *available)
      prefetch_.ahead(n + 1, pixel_time(n + 1, 0, 0).to_seconds());
    image_ = f.grey;
    if (!depth_sinks_.empty()) {
      if (f.depth.empty())
        depth_ = cv::Mat::zeros(f.grey.size(), CV_16UC1);
      else if (!f.depth.isContinuous() || f.depth.type() != CV_16UC1)
        depth_ = f.depth.clone();
      else
        depth_ = f.depth;
    }
    truth_.record(n, f);
    frames_.start(n, start);
    if (frame_valid_wave_) frame_valid_wave_->set(start, 1);
    frame_started.notify(sc_core::SC_ZERO_TIME);

    for (uint32_t y = 0; y < timing_.height; ++y) {
      if (per_pixel) {
        for (uint32_t x = 0; x < width; ++x) {
          wait(pixel_time(n, y, x) - sc_core::sc_time_stamp());
          deliver(n, y, x, 1);
        }
      } else {
        wait(pixel_time(n, y, 0) - sc_core::sc_time_stamp());
        deliver(n, y, 0, width);
      }
      lines_.add();
      if (line_valid_wave_) {
        line_valid_wave_->set(pixel_time(n, y, 0), 1);
        line_valid_wave_->set(pixel_time(n, y, width), 0);
      }
      if (tracer_.on(TraceCategory::Camera)) {
        tracer_.complete(TraceCategory::Camera, line_track_, "line " + std::to_string(y),
                         pixel_time(n, y, 0), pixel_time(n, y, width),
                         {{"frame", n}, {"line", static_cast<uint64_t>(y)}});
      }
    }

    const sc_core::sc_time end = pixel_clock_.edge(timing_.readout_end_edge(n));
    wait(end - sc_core::sc_time_stamp());
    ++frames_read_out_;
    if (frame_valid_wave_) frame_valid_wave_->set(end, 0);
    tracer_.complete(TraceCategory::Camera, track_, "frame " + std::to_string(n), start, end,
                     {{"frame", n}, {"lines", timing_.height}});
    frame_read_out.notify(sc_core::SC_ZERO_TIME);
    frames_.set_time(n, readout_column_, end);
  }
  exhausted_ = true;
}

std::optional<PinholeIntrinsics> Camera::intrinsics() const {
  const CameraSourceConfig::Intrinsics& k = config_.source.intrinsics;
  if (k.given())
    return PinholeIntrinsics{
        k.fx, k.fy, k.cx, k.cy, static_cast<int>(config_.width), static_cast<int>(config_.height)};
  return source_->intrinsics();
}

void Camera::finish() {
  prefetch_.drop();
  if (!config_.enabled) return;  // no camera, no truth
  truth_.finish(intrinsics());
}

}  // namespace vp
