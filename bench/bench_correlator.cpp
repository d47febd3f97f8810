// The correlator core on a synthetic VGA frame: 20 slots with 25 x 25
// windows (the tracker's default), each pixel's descriptor computed once,
// against the same search by brute force (a descriptor per pixel per window).
#include <benchmark/benchmark.h>

#include "ip/correlator/core.h"
#include "synthetic_frame.h"

namespace {

const cv::Mat& frame() {
  return bench::synthetic_vga_frame();
}

fast_brief::ImageView view() {
  return bench::view(frame());
}

std::vector<correlator::Slot> slots(int overlap) {
  // A 5 x 4 grid of windows; `overlap` pixels shared with each neighbour.
  std::vector<correlator::Slot> s(20);
  for (int i = 0; i < 20; ++i) {
    const int cx = 100 + (i % 5) * (25 - overlap), cy = 100 + (i / 5) * (25 - overlap);
    s[static_cast<size_t>(i)].enabled = true;
    s[static_cast<size_t>(i)].window = {cx - 12, cy - 12, cx + 12, cy + 12};
    s[static_cast<size_t>(i)].descriptor = fast_brief::brief(view(), cx + 3, cy - 2);
  }
  return s;
}

void BM_CorrelateOnce(benchmark::State& state) {
  const auto s = slots(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(correlator::correlate(view(), s).data());
}
BENCHMARK(BM_CorrelateOnce)->Arg(0)->Arg(12)->Unit(benchmark::kMicrosecond);

void BM_CorrelateBruteForce(benchmark::State& state) {
  const auto s = slots(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::vector<correlator::Result> results(s.size());
    for (size_t i = 0; i < s.size(); ++i)
      for (int y = s[i].window.y0; y <= s[i].window.y1; ++y)
        for (int x = s[i].window.x0; x <= s[i].window.x1; ++x) {
          const int d = correlator::hamming(s[i].descriptor, fast_brief::brief(view(), x, y));
          if (!results[i].valid || d < results[i].distance) results[i] = {true, d, x, y};
        }
    benchmark::DoNotOptimize(results.data());
  }
}
BENCHMARK(BM_CorrelateBruteForce)->Arg(0)->Arg(12)->Unit(benchmark::kMicrosecond);

}  // namespace
