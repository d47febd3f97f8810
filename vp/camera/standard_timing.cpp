#include "standard_timing.h"

#include <algorithm>
#include <cmath>

namespace vp {

const std::vector<StandardTiming>& standard_timings() {
  static const std::vector<StandardTiming> timings = {
      {"vga", 640, 480, 800, 525, 25175000, "VESA DMT 640x480@60"},
      {"svga", 800, 600, 1056, 628, 40000000, "VESA DMT 800x600@60"},
      {"xga", 1024, 768, 1344, 806, 65000000, "VESA DMT 1024x768@60"},
      {"720p", 1280, 720, 1650, 750, 74250000, "CEA-861 VIC 4, 1280x720p60"},
      {"1080p", 1920, 1080, 2200, 1125, 148500000, "CEA-861 VIC 16, 1920x1080p60"},
  };
  return timings;
}

const StandardTiming* find_standard_timing(const std::string& name) {
  for (const auto& t : standard_timings()) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

const StandardTiming* standard_timing_for_size(uint64_t width, uint64_t height) {
  for (const auto& t : standard_timings()) {
    if (t.width == width && t.height == height) return &t;
  }
  return nullptr;
}

namespace {

// CVT's vertical sync width in lines, from the aspect ratio of the active size.
uint64_t cvt_v_sync(uint64_t width, uint64_t height) {
  auto is = [&](uint64_t a, uint64_t b) { return width * b == height * a; };
  if (is(4, 3)) return 4;
  if (is(16, 9)) return 5;
  if (is(16, 10)) return 6;
  if (is(5, 4) || is(15, 9)) return 7;
  return 10;
}

}  // namespace

DerivedTiming cvt_reduced_blanking(uint64_t width, uint64_t height, double refresh_hz,
                                   bool round_up, uint64_t given_h_total, uint64_t given_v_total) {
  constexpr uint64_t kHBlank = 160;          // RB_H_BLANK, pixels
  constexpr double kMinVBlankUs = 460.0;     // RB_MIN_V_BLANK
  constexpr uint64_t kVFrontPorch = 3;       // RB_V_FPORCH, lines
  constexpr uint64_t kMinVBackPorch = 6;     // MIN_V_BPORCH, lines
  constexpr uint64_t kClockStepHz = 250000;  // CLOCK_STEP

  DerivedTiming t{};
  t.h_total = given_h_total ? given_h_total : width + kHBlank;
  if (given_v_total) {
    t.v_total = given_v_total;
  } else {
    const double h_period_est_us = (1e6 / refresh_hz - kMinVBlankUs) / static_cast<double>(height);
    const uint64_t vbi_lines =
        static_cast<uint64_t>(std::floor(kMinVBlankUs / h_period_est_us)) + 1;
    const uint64_t min_vbi_lines = kVFrontPorch + cvt_v_sync(width, height) + kMinVBackPorch;
    t.v_total = height + std::max(vbi_lines, min_vbi_lines);
  }
  const long double clocks_per_second =
      static_cast<long double>(refresh_hz) * static_cast<long double>(t.h_total * t.v_total);
  const long double steps = clocks_per_second / kClockStepHz;
  t.pclk_hz = static_cast<uint64_t>(round_up ? std::ceil(steps) : std::floor(steps)) * kClockStepHz;
  return t;
}

}  // namespace vp
