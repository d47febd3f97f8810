#include "core.h"

#include <algorithm>

#include "brief_pattern.h"

namespace fast_brief {

const int kCircle[16][2] = {{0, 3},  {1, 3},  {2, 2},  {3, 1},   {3, 0},   {3, -1},
                            {2, -2}, {1, -3}, {0, -3}, {-1, -3}, {-2, -2}, {-3, -1},
                            {-3, 0}, {-3, 1}, {-2, 2}, {-1, 3}};

int fast_score(const ImageView& image, int x, int y) {
  const int v = image.at(x, y);
  int d[16];
  for (int k = 0; k < 16; ++k) d[k] = v - image.at(x + kCircle[k][0], y + kCircle[k][1]);
  int best = -1000;
  for (int start = 0; start < 16; ++start) {
    int darker = 1000, brighter = 1000;  // the arc's smallest v - I, and smallest I - v
    for (int i = 0; i < 9; ++i) {
      const int di = d[(start + i) % 16];
      darker = std::min(darker, di);
      brighter = std::min(brighter, -di);
    }
    best = std::max({best, darker, brighter});
  }
  return best - 1;
}

std::vector<Corner> detect(const ImageView& image, int threshold, bool nms) {
  threshold = std::clamp(threshold, 0, 255);
  std::vector<Corner> out;
  if (image.width < 7 || image.height < 7) return out;
  // Each pixel's score where it is a corner, 0 elsewhere (what the NMS compares).
  const auto w = static_cast<size_t>(image.width);
  std::vector<int> score(w * static_cast<size_t>(image.height), 0);
  std::vector<bool> corner(score.size(), false);
  for (int y = 3; y < image.height - 3; ++y) {
    for (int x = 3; x < image.width - 3; ++x) {
      // Any 9-pixel arc holds two of the circle pixels 0, 4, 8, 12: unless two
      // of them are beyond the threshold the same way, there is no corner.
      const int v = image.at(x, y);
      int brighter = 0, darker = 0;
      for (int k = 0; k < 16; k += 4) {
        const int p = image.at(x + kCircle[k][0], y + kCircle[k][1]);
        brighter += p > v + threshold;
        darker += p < v - threshold;
      }
      if (brighter < 2 && darker < 2) continue;
      const int s = fast_score(image, x, y);
      if (s < threshold) continue;
      score[static_cast<size_t>(y) * w + static_cast<size_t>(x)] = s;
      corner[static_cast<size_t>(y) * w + static_cast<size_t>(x)] = true;
    }
  }
  for (int y = 3; y < image.height - 3; ++y) {
    for (int x = 3; x < image.width - 3; ++x) {
      const size_t i = static_cast<size_t>(y) * w + static_cast<size_t>(x);
      if (!corner[i]) continue;
      const int s = score[i];
      bool greatest = true;
      for (int dy = -1; dy <= 1 && nms && greatest; ++dy)
        for (int dx = -1; dx <= 1 && greatest; ++dx)
          if ((dx || dy) && score[i + static_cast<size_t>(dy * image.width + dx)] >= s)
            greatest = false;
      if (greatest) out.push_back({x, y, s});
    }
  }
  return out;
}

Descriptor brief(const ImageView& image, int x, int y) {
  Descriptor d{};
  for (int m = 0; m < BRIEF_PAIRS; ++m) {
    const signed char* p = brief_pattern[m];
    if (image.at(x + p[0], y + p[1]) < image.at(x + p[2], y + p[3]))
      d[static_cast<size_t>(m / 8)] |= static_cast<uint8_t>(1u << (m % 8));
  }
  return d;
}

}  // namespace fast_brief
