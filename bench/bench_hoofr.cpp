// The HOOFR cores on synthetic frames (room_box, circle): the extractor on
// one VGA frame and one 720p frame, and the matcher on two consecutive
// frames' keypoints (queries of the first against the second). The IP
// models will be measured here against these (goal: each at most 2x its
// core, issue 16).
#include <benchmark/benchmark.h>

#include "ip/hoofr_extract/core.h"
#include "ip/hoofr_match/core.h"
#include "synthetic_frame.h"

namespace {

cv::Mat render(int width, int height, double t) {
  cv::Mat grey, depth;
  vp::SyntheticScene("room_box", 1)
      .render(vp::Trajectory("circle", 0.5, 1).at(t),
              vp::PinholeIntrinsics::from_fov(width, height, 60), grey, depth);
  return grey;
}

void BM_HoofrExtractCore(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const cv::Mat grey = render(width, height, 0.5);
  std::vector<hoofr::Keypoint> keypoints;
  for (auto _ : state) {
    keypoints = hoofr::extract(bench::view(grey), {});
    benchmark::DoNotOptimize(keypoints.data());
  }
  state.counters["keypoints"] = static_cast<double>(keypoints.size());
}
BENCHMARK(BM_HoofrExtractCore)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond);

hoofr::MatchTable table_of(const cv::Mat& grey) {
  std::vector<uint32_t> start;
  const auto keypoints = hoofr::extract(bench::view(grey), {}, &start);
  hoofr::MatchTable t;
  for (const auto& k : keypoints) {
    t.descriptors.push_back(k.descriptor);
    t.cells.push_back(static_cast<uint16_t>(k.cell));
  }
  t.cell_start = start;
  return t;
}

void BM_HoofrMatchCore(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const hoofr::MatchTable previous = table_of(render(width, height, 0.5));
  const hoofr::MatchTable current = table_of(render(width, height, 0.5 + 1.0 / 30));
  std::vector<hoofr::MatchResult> results;
  for (auto _ : state) {
    results = hoofr::match(previous, current);
    benchmark::DoNotOptimize(results.data());
  }
  uint64_t comparisons = 0;
  for (const auto& r : results) comparisons += r.candidates;
  state.counters["queries"] = static_cast<double>(results.size());
  state.counters["comparisons"] = static_cast<double>(comparisons);
}
BENCHMARK(BM_HoofrMatchCore)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond);

}  // namespace
