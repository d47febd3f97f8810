// The FAST + BRIEF core against OpenCV on one synthetic VGA frame (t = 20,
// NMS): cv::FAST alone, the core's detection alone, and the core's
// detection plus a BRIEF-128 descriptor per corner. No SystemC in the core;
// the binary shares the SystemC entry point of the other benchmarks.
#include <benchmark/benchmark.h>

#include <opencv2/features2d.hpp>

#include "ip/fast_brief/core.h"
#include "ip/fast_brief/stream_extractor.h"
#include "vp/camera/synthetic_scene.h"

namespace {

const cv::Mat& frame() {
  static const cv::Mat grey = [] {
    cv::Mat g, depth;
    vp::SyntheticScene("room_box", 1)
        .render(vp::Trajectory("circle", 0.5, 1).at(0.5),
                vp::PinholeIntrinsics::from_fov(640, 480, 60), g, depth);
    return g;
  }();
  return grey;
}

fast_brief::ImageView view(const cv::Mat& m) {
  return {m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)};
}

void BM_OpenCvFast(benchmark::State& state) {
  std::vector<cv::KeyPoint> kp;
  for (auto _ : state) {
    cv::FAST(frame(), kp, 20, true, cv::FastFeatureDetector::TYPE_9_16);
    benchmark::DoNotOptimize(kp.data());
  }
  state.counters["corners"] = static_cast<double>(kp.size());
}
BENCHMARK(BM_OpenCvFast)->Unit(benchmark::kMillisecond);

void BM_CoreFast(benchmark::State& state) {
  std::vector<fast_brief::Corner> corners;
  for (auto _ : state) {
    corners = fast_brief::detect(view(frame()), 20, true);
    benchmark::DoNotOptimize(corners.data());
  }
  state.counters["corners"] = static_cast<double>(corners.size());
}
BENCHMARK(BM_CoreFast)->Unit(benchmark::kMillisecond);

void BM_CoreFastBrief(benchmark::State& state) {
  std::vector<fast_brief::Descriptor> descriptors;
  for (auto _ : state) {
    const auto corners = fast_brief::detect(view(frame()), 20, true);
    descriptors.clear();
    // BRIEF needs the 9 x 9 patch: corners 4 pixels from the border.
    for (const auto& c : corners)
      if (c.x >= 4 && c.y >= 4 && c.x < frame().cols - 4 && c.y < frame().rows - 4)
        descriptors.push_back(fast_brief::brief(view(frame()), c.x, c.y));
    benchmark::DoNotOptimize(descriptors.data());
  }
  state.counters["descriptors"] = static_cast<double>(descriptors.size());
}
BENCHMARK(BM_CoreFastBrief)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// The IP model's datapath (ip/fast_brief/stream_extractor.h): the frame pushed
// line by line, as the camera's line-mode beats bring it; FAST, NMS and a
// descriptor for every feature.
void BM_StreamExtractor(benchmark::State& state) {
  fast_brief::StreamExtractor ex(frame().cols, frame().rows);
  std::vector<fast_brief::Feature> features;
  for (auto _ : state) {
    features.clear();
    ex.start_frame(20, true);
    for (int y = 0; y < frame().rows; ++y)
      ex.push(y, 0, frame().ptr<uint8_t>(y), frame().cols, features);
    benchmark::DoNotOptimize(features.data());
  }
  state.counters["features"] = static_cast<double>(features.size());
}
BENCHMARK(BM_StreamExtractor)->Unit(benchmark::kMillisecond);

}  // namespace
