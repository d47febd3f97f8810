// The camera: a pixel-clock source. Each frame's image comes from the image
// source at the frame's start; its active pixels go to the subscribed sinks
// as a video stream (video_stream.h) at their exact pixel-clock times, a beat
// per line (camera.mode: line) or per pixel (camera.mode: pixel). Each
// frame's start (its first active pixel) and readout end (its last active
// pixel clocked out) go to the frame table; `frame_started` and
// `frame_read_out` events let consumers follow it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <systemc>
#include <vector>

#include "ground_truth.h"
#include "image_source.h"
#include "prefetch.h"
#include "video_stream.h"
#include "video_timing.h"
#include "vp/camera/camera_config.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/frame_table.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/kernel/waves.h"

namespace vp {

class Camera : public sc_core::sc_module {
 public:
  sc_core::sc_event frame_started;
  sc_core::sc_event frame_read_out;

  Camera(sc_core::sc_module_name name, const CameraConfig& config,
         std::unique_ptr<ImageSource> source, GroundTruthRecorder& truth, FrameTable& frames,
         StatsRegistry& stats, Tracer& tracer);

  void subscribe(VideoSink& sink) { sinks_.push_back(&sink); }
  // waves.vcd: camera.frame_valid (first pixel to read-out end) and
  // camera.line_valid (each line's first pixel to the end of its last).
  void attach_waves(Waves& waves) {
    frame_valid_wave_ = waves.signal("camera.frame_valid", 1);
    line_valid_wave_ = waves.signal("camera.line_valid", 1);
  }
  // The depth stream (16-bit pixels) into `sink`, beat for beat with the
  // grey one: the source's depth image, or zeros (no measurement) for a
  // frame without one.
  void subscribe_depth(VideoSink& sink) { depth_sinks_.push_back(&sink); }

  const VideoTiming& timing() const { return timing_; }
  // Time of pixel (x, y) of frame n.
  sc_core::sc_time pixel_time(uint64_t frame, uint64_t y, uint64_t x) const {
    return pixel_clock_.edge(timing_.pixel_edge(frame, y, x));
  }
  uint64_t frames_read_out() const { return frames_read_out_; }
  // The source's frames, if it has a fixed number.
  std::optional<uint64_t> source_frames() const { return source_->count(); }
  // True once a finite source has delivered its last frame and it has been read out.
  bool source_exhausted() const { return exhausted_; }
  // Frames taken from the prefetch, and those the source had to be asked for
  // when they were needed (a frame or time other than the one prefetched).
  uint64_t prefetch_hits() const { return prefetch_.hits(); }
  uint64_t prefetch_misses() const { return prefetch_.misses(); }

  // The camera model of the streamed images: camera.source.intrinsics when
  // given, else the source's (nullopt: unknown).
  std::optional<PinholeIntrinsics> intrinsics() const;

  // camera.delivery: memory. `store(n, image)` puts frames 0 .. frames - 1
  // in memory before the run (each frame's truth recorded as the live camera
  // would, at its capture time n / fps); the VDMA's read channel streams them
  // and reports each frame's first pixel and its last pixel out, which are
  // the frame's t_start_ns and t_end_ns.
  void fill_store(uint64_t frames, const std::function<void(uint64_t, const cv::Mat&)>& store);
  void stream_started(uint64_t frame, const sc_core::sc_time& first_pixel);
  void stream_read_out(uint64_t frame, const sc_core::sc_time& last_pixel_out);

  void finish();

 private:
  void run();
  void deliver(uint64_t frame, uint32_t y, uint32_t x, uint32_t count);

  CameraConfig config_;
  VideoTiming timing_;
  ClockDomain pixel_clock_;
  std::unique_ptr<ImageSource> source_;
  FramePrefetcher prefetch_;  // frame n + 1 is fetched while frame n streams
  GroundTruthRecorder& truth_;
  FrameTable& frames_;
  int readout_column_;
  uint64_t frames_read_out_ = 0;
  bool exhausted_ = false;
  cv::Mat image_, depth_;
  std::vector<VideoSink*> sinks_, depth_sinks_;
  Counter& lines_;
  Tracer& tracer_;
  TraceTrack track_;
  TraceTrack line_track_;
  WaveSignal* frame_valid_wave_ = nullptr;
  WaveSignal* line_valid_wave_ = nullptr;
};

}  // namespace vp
