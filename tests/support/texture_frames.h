// Frames a test writes to disk at the size it needs, as a folder source
// would find them.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace test {

// `count` frames of a texture of 6 x 6-pixel cells of random grey levels,
// blurred as a lens would (flat cells give plateaus of equal FAST scores that
// non-maximum suppression removes), that scrolls 2 pixels left per frame
// (new texture enters at the right edge), written as PNGs into `dir`.
inline void write_scrolling_texture(const std::string& dir, int width, int height, int count) {
  std::filesystem::create_directories(dir);
  cv::RNG rng(14);
  const int cell = 6, span = width + 2 * count + cell;
  cv::Mat texture(height, span, CV_8UC1);
  for (int y = 0; y < height; y += cell) {
    for (int x = 0; x < span; x += cell) {
      texture(cv::Rect(x, y, std::min(cell, span - x), std::min(cell, height - y)))
          .setTo(rng.uniform(20, 236));
    }
  }
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), 1.0);
  for (int n = 0; n < count; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%03d.png", n);
    ASSERT_TRUE(cv::imwrite(dir + name, texture(cv::Rect(2 * n, 0, width, height))));
  }
}

}  // namespace test
