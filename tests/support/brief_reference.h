// A BRIEF-128 written from ip/fast_brief/README.md's definition alone, for
// the tests: the pair table regenerated from the documented generator
// (SplitMix64 from seed 0x5EED0001, Box-Muller normals times sigma = 9/5,
// rounded, clipped to [-4, 4], repeated and degenerate pairs skipped), bit m
// = I(p0) < I(p1), bit m in bit m % 8 of byte m / 8, coordinates clamped to
// the image. Shares no code with the core, its table or the firmware.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace test {

using BriefPair = std::array<int, 4>;  // x0, y0, x1, y1

inline std::vector<BriefPair> regenerate_brief_pattern(uint64_t seed = 0x5EED0001u,
                                                       int pairs = 128) {
  uint64_t state = seed;
  auto next = [&] {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  auto uniform = [&] { return static_cast<double>(next() >> 11) * 0x1.0p-53; };
  auto coord = [&] {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    const long v = std::lround(1.8 * std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2));
    return static_cast<int>(std::clamp(v, -4L, 4L));
  };
  std::set<std::tuple<int, int, int, int>> seen;
  std::vector<BriefPair> table;
  while (static_cast<int>(table.size()) < pairs) {
    const int a = coord(), b = coord(), c = coord(), d = coord();
    if ((a == c && b == d) || seen.count({a, b, c, d}) || seen.count({c, d, a, b})) continue;
    seen.insert({a, b, c, d});
    table.push_back({a, b, c, d});
  }
  return table;
}

// The descriptor of (x, y) in `grey` (CV_8UC1) as 32 lowercase hex digits, byte 0 first.
inline std::string reference_brief_hex(const cv::Mat& grey, int x, int y,
                                       const std::vector<BriefPair>& pattern) {
  auto at = [&](int px, int py) {
    return grey.at<uint8_t>(std::clamp(py, 0, grey.rows - 1), std::clamp(px, 0, grey.cols - 1));
  };
  std::array<uint8_t, 16> bytes{};
  for (size_t m = 0; m < pattern.size(); ++m) {
    const BriefPair& p = pattern[m];
    if (at(x + p[0], y + p[1]) < at(x + p[2], y + p[3]))
      bytes[m / 8] = static_cast<uint8_t>(bytes[m / 8] | (1u << (m % 8)));
  }
  static const char* const hex = "0123456789abcdef";
  std::string s;
  for (uint8_t b : bytes) {
    s += hex[b >> 4];
    s += hex[b & 15];
  }
  return s;
}

}  // namespace test
