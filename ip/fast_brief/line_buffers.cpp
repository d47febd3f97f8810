#include "line_buffers.h"

#include <algorithm>
#include <cstring>

#include "brief_pattern.h"

namespace fast_brief {

LineBuffers::LineBuffers(int width, int height)
    : width_(width),
      height_(height),
      // Padded: describe_run's 16-pixel blocks may read past a line's end.
      lines_(static_cast<size_t>(kLines) * static_cast<size_t>(width) + kRunPadding, 0) {}

void LineBuffers::store(int y, int first, const uint8_t* pixels, int count) {
  std::memcpy(&lines_[static_cast<size_t>(y % kLines) * static_cast<size_t>(width_) +
                      static_cast<size_t>(first)],
              pixels, static_cast<size_t>(count));
}

const uint8_t* LineBuffers::line(int y) const {
  y = std::clamp(y, 0, height_ - 1);
  return &lines_[static_cast<size_t>(y % kLines) * static_cast<size_t>(width_)];
}

Descriptor LineBuffers::describe(int x, int y) const {
  const uint8_t* rows[9];
  for (int dy = -4; dy <= 4; ++dy) rows[dy + 4] = line(y + dy);
  Descriptor d{};
  if (x >= 4 && x < width_ - 4) {
    // A byte at a time in a register (the IP model's hottest loop: a corner
    // of every NMS maximum, thousands a frame).
    for (int byte = 0; byte < BRIEF_PAIRS / 8; ++byte) {
      unsigned bits = 0;
      for (int b = 0; b < 8; ++b) {
        const signed char* p = brief_pattern[byte * 8 + b];
        bits |= static_cast<unsigned>(rows[p[1] + 4][x + p[0]] < rows[p[3] + 4][x + p[2]]) << b;
      }
      d[static_cast<size_t>(byte)] = static_cast<uint8_t>(bits);
    }
    return d;
  }
  auto pixel = [&](int dx, int dy) { return rows[dy + 4][std::clamp(x + dx, 0, width_ - 1)]; };
  for (int m = 0; m < BRIEF_PAIRS; ++m) {
    const signed char* p = brief_pattern[m];
    const bool bit = pixel(p[0], p[1]) < pixel(p[2], p[3]);
    d[static_cast<size_t>(m / 8)] |= static_cast<uint8_t>(bit << (m % 8));
  }
  return d;
}

void LineBuffers::describe_run(int x0, int count, int y, Descriptor* out) const {
  // A block of pixels, pair by pair: each comparison is a row of one-byte
  // lanes the compiler turns into vector compares; a descriptor byte of
  // every pixel of the block collects eight of them. Always 16 lanes (one
  // SSE2 register, no scalar tail): the lanes beyond the run read pixels of
  // the next line or the padding and are not stored.
  constexpr int kBlock = 16;
  static_assert(kRunPadding >= static_cast<size_t>(kBlock) + 4,
                "a block's last lane reads 4 pixels on");
  const uint8_t* rows[9];
  for (int dy = -4; dy <= 4; ++dy) rows[dy + 4] = line(y + dy);
  const int interior_begin = std::max(x0, 4);
  const int interior_end = std::min(x0 + count, width_ - 4);
  int x = x0;
  for (; x < std::min(interior_begin, x0 + count); ++x) out[x - x0] = describe(x, y);
  using Lanes = uint8_t __attribute__((vector_size(kBlock)));  // GCC/Clang vector extension
  auto load = [](const uint8_t* p) {
    Lanes v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  while (x < interior_end) {
    const int n = std::min(kBlock, interior_end - x);  // windows are often narrower than a block
    for (int byte = 0; byte < BRIEF_PAIRS / 8; ++byte) {
      Lanes bits = {};
      for (int b = 0; b < 8; ++b) {
        const signed char* p = brief_pattern[byte * 8 + b];
        const Lanes first = load(rows[p[1] + 4] + x + p[0]);
        const Lanes second = load(rows[p[3] + 4] + x + p[2]);
        // A lane-wise compare gives all ones where true: its top bit, moved to bit b.
        bits |= (reinterpret_cast<Lanes>(first < second) >> 7) << b;
      }
      for (int i = 0; i < n; ++i) out[x - x0 + i][static_cast<size_t>(byte)] = bits[i];
    }
    x += n;
  }
  for (; x < x0 + count; ++x) out[x - x0] = describe(x, y);
}

}  // namespace fast_brief
