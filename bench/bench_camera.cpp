// The camera stream's two modes (camera.mode): a VGA frame delivered a line
// per beat and a pixel per beat, to a sink that reads every pixel. One
// elaboration holds both cameras; the pixel-mode camera starts after the
// line-mode camera's frames are done, so each benchmark times its own window
// of simulated time. Goal: line mode at least 50x faster.
#include <benchmark/benchmark.h>

#include <chrono>
#include <optional>
#include <systemc>

#include "vp/camera/camera.h"

namespace {

constexpr uint64_t kFrames = 3;

class FixedImageSource : public vp::ImageSource {
 public:
  FixedImageSource() : image_(480, 640, CV_8UC1) {
    cv::RNG rng(1);  // the same image for both cameras
    rng.fill(image_, cv::RNG::UNIFORM, 0, 256);
  }
  vp::SourceFrame frame(uint64_t, double start_s) override {
    vp::SourceFrame f;
    f.grey = image_;
    f.stamp = start_s;
    return f;
  }
  std::optional<uint64_t> count() const override { return kFrames; }

 private:
  cv::Mat image_;
};

struct SummingSink : vp::VideoSink {
  uint64_t sum = 0, pixels = 0;
  void on_video(const vp::VideoBeat& b) override {
    for (uint32_t i = 0; i < b.count; ++i) sum += b.pixels[i];
    pixels += b.count;
  }
};

struct TwoCameras {
  vp::Tracer tracer;
  vp::StatsRegistry stats_line, stats_pixel;
  vp::FrameTable frames_line{tracer}, frames_pixel{tracer};
  vp::GroundTruthRecorder truth{{}};
  vp::CameraConfig line_config = [] {
    vp::CameraConfig c;
    c.mode = "line";
    return c;
  }();
  vp::CameraConfig pixel_config = [] {
    vp::CameraConfig c;
    c.mode = "pixel";
    c.start = vp::Duration::from_ms(100);  // after the line-mode camera's three frames (50 ms)
    return c;
  }();
  vp::Camera line{"line_camera", line_config, std::make_unique<FixedImageSource>(),
                  truth,         frames_line, stats_line,
                  tracer};
  vp::Camera pixel{"pixel_camera", pixel_config, std::make_unique<FixedImageSource>(),
                   truth,          frames_pixel, stats_pixel,
                   tracer};
  SummingSink line_sink, pixel_sink;
  TwoCameras() {
    line.subscribe(line_sink);
    pixel.subscribe(pixel_sink);
  }
};

TwoCameras& cameras() {
  static TwoCameras c;
  return c;
}
double g_line_seconds = 0;

void BM_CameraLineMode(benchmark::State& state) {
  TwoCameras& c = cameras();
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_MS));  // [0, 100 ms): line mode only
    g_line_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["frames"] = static_cast<double>(c.line.frames_read_out());
  state.counters["pixels"] = static_cast<double>(c.line_sink.pixels);
  state.counters["frames_per_s"] = static_cast<double>(c.line.frames_read_out()) / g_line_seconds;
}
BENCHMARK(BM_CameraLineMode)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_CameraPixelMode(benchmark::State& state) {
  TwoCameras& c = cameras();
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_MS));  // [100, 200 ms): pixel mode
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["frames"] = static_cast<double>(c.pixel.frames_read_out());
  state.counters["pixels"] = static_cast<double>(c.pixel_sink.pixels);
  state.counters["frames_per_s"] = static_cast<double>(c.pixel.frames_read_out()) / seconds;
  state.counters["line_mode_speedup"] = seconds / g_line_seconds;
  if (c.pixel_sink.sum != c.line_sink.sum)
    state.SkipWithError("the two modes delivered different pixels");
}
BENCHMARK(BM_CameraPixelMode)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
