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
  return fast_score_from_differences(d);
}

int fast_score_from_differences(const int d[16]) {
  // The smallest of each 9 contiguous differences (and of their negations),
  // by doubling windows: 2, 4, 8, then the 9th; the score is the best arc's.
  int dark[32], bright[32];
  for (int k = 0; k < 32; ++k) {
    dark[k] = d[k % 16];
    bright[k] = -d[k % 16];
  }
  int best = -1000;
  int dark2[30], bright2[30], dark4[28], bright4[28];
  for (int k = 0; k < 30; ++k) {
    dark2[k] = std::min(dark[k], dark[k + 1]);
    bright2[k] = std::min(bright[k], bright[k + 1]);
  }
  for (int k = 0; k < 28; ++k) {
    dark4[k] = std::min(dark2[k], dark2[k + 2]);
    bright4[k] = std::min(bright2[k], bright2[k + 2]);
  }
  for (int k = 0; k < 16; ++k) {
    const int dark9 = std::min({dark4[k], dark4[k + 4], dark[k + 8]});
    const int bright9 = std::min({bright4[k], bright4[k + 4], bright[k + 8]});
    best = std::max({best, dark9, bright9});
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
  if (x >= 4 && y >= 4 && x < image.width - 4 && y < image.height - 4) {
    // The whole patch is in the image: no clamping.
    const uint8_t* centre = image.data + y * image.stride + x;
    for (int m = 0; m < BRIEF_PAIRS; ++m) {
      const signed char* p = brief_pattern[m];
      const bool bit = centre[p[1] * image.stride + p[0]] < centre[p[3] * image.stride + p[2]];
      d[static_cast<size_t>(m / 8)] |= static_cast<uint8_t>(bit << (m % 8));
    }
    return d;
  }
  auto pixel = [&](int px, int py) {
    return image.at(std::clamp(px, 0, image.width - 1), std::clamp(py, 0, image.height - 1));
  };
  for (int m = 0; m < BRIEF_PAIRS; ++m) {
    const signed char* p = brief_pattern[m];
    const bool bit = pixel(x + p[0], y + p[1]) < pixel(x + p[2], y + p[3]);
    d[static_cast<size_t>(m / 8)] |= static_cast<uint8_t>(bit << (m % 8));
  }
  return d;
}

}  // namespace fast_brief
