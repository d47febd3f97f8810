// FAST-9/16 + BRIEF-128 (seed 001, ../shared/ALGORITHMS.md): the algorithm
// as plain C++, no SystemC and no OpenCV. It is the functional engine of the
// IP's stream model and the reference its firmware twin is checked against.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fast_brief {

// A grey image in memory: row y starts at data + y * stride.
struct ImageView {
  const uint8_t* data;
  int width, height;
  std::ptrdiff_t stride;
  uint8_t at(int x, int y) const { return data[y * stride + x]; }
};

// The circle of 16 pixels of radius 3, k = 0..15, as OpenCV orders it.
extern const int kCircle[16][2];

// FAST score as OpenCV defines it: the largest threshold t for which the
// pixel is still a corner (9 contiguous circle pixels all brighter than
// v + t or all darker than v - t, strictly), i.e. the best 9-arc's smallest
// difference minus 1; -1 or less when no arc is all brighter or all darker.
int fast_score(const ImageView& image, int x, int y);
// The same from the 16 differences d[k] = centre - circle pixel k.
int fast_score_from_differences(const int d[16]);

struct Corner {
  int x, y;
  int score;
  bool operator==(const Corner& o) const { return x == o.x && y == o.y && score == o.score; }
};

// Corners of rows and columns 3 .. size - 4 in raster order whose score is at
// least `threshold` (0..255); with `nms`, only those whose score is strictly
// greater than each of their 8 neighbours' (a non-corner counts as 0).
std::vector<Corner> detect(const ImageView& image, int threshold, bool nms);

// BRIEF-128 on the 9 x 9 patch: bit m is 1 when I(p0) < I(p1) for pair m of
// the pattern (brief_pattern.h); bit m is bit (m % 8) of byte m / 8. A pixel
// of the patch outside the image reads as the nearest pixel of the image
// (coordinates clamped; ours), so corners 3 pixels from the border have one.
using Descriptor = std::array<uint8_t, 16>;
Descriptor brief(const ImageView& image, int x, int y);

}  // namespace fast_brief
