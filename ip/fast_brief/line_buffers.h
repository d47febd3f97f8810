// The window storage of the IPs that work on the pixel stream: 8 line
// buffers plus the line arriving (row y of the image in slot y % 9), read
// with rows clamped to the image, and the BRIEF-128 descriptor of a pixel
// whose 9 x 9 patch has arrived, the edge pixels repeated outside the image
// exactly as fast_brief::brief() does. Plain C++.
#pragma once

#include <cstdint>
#include <vector>

#include "core.h"

namespace fast_brief {

class LineBuffers {
 public:
  static constexpr int kLines = 9;
  static constexpr size_t kRunPadding = 32;  // bytes after the last line

  LineBuffers(int width, int height);

  // Pixels first .. first + count - 1 of line y.
  void store(int y, int first, const uint8_t* pixels, int count);
  // Row y, clamped to the image (it must be one of the last 9 stored).
  const uint8_t* line(int y) const;
  // BRIEF of pixel (x, y): rows y - 4 .. y + 4 (clamped) must be stored.
  Descriptor describe(int x, int y) const;
  // describe(x, y) of pixels x0 .. x0 + count - 1 into out[0 .. count - 1]:
  // the same descriptors, the interior ones many pixels at a time (the
  // correlator describes every pixel of its windows).
  void describe_run(int x0, int count, int y, Descriptor* out) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  std::vector<uint8_t> lines_;
};

}  // namespace fast_brief
