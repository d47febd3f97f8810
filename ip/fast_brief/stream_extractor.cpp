#include "stream_extractor.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fast_brief {

namespace {

// True when the 16-bit circle mask holds 9 contiguous set bits, wrapping.
bool has_arc_of_nine(uint32_t mask) {
  uint32_t m = mask | (mask << 16);
  uint32_t run = m & (m >> 1);  // runs of 2
  run &= run >> 2;              // 4
  run &= run >> 4;              // 8
  run &= m >> 8;                // 9
  return run != 0;
}

}  // namespace

StreamExtractor::StreamExtractor(int width, int height)
    : width_(width),
      height_(height),
      lines_(width, height),
      scores_(3 * static_cast<size_t>(width), 0),
      corner_columns_(3) {
  if (width < 7 || height < 7)
    throw std::invalid_argument("FAST + BRIEF: the image must be at least 7 x 7 pixels");
}

void StreamExtractor::start_frame(int threshold, bool nms) {
  threshold_ = std::clamp(threshold, 0, 255);
  nms_ = nms;
  next_x_ = next_y_ = 0;
  score_row_ = score_col_ = 3;
  decide_row_ = decide_col_ = 3;
}

void StreamExtractor::push(int y, int first, const uint8_t* pixels, int count,
                           std::vector<Feature>& decided) {
  if (y != next_y_ || first != next_x_ || count < 0 || first + count > width_)
    throw std::logic_error("FAST + BRIEF: pixels out of raster order (line " + std::to_string(y) +
                           ", column " + std::to_string(first) + ")");
  if (count == 0) return;
  lines_.store(y, first, pixels, count);
  next_x_ = first + count;
  // The furthest decision position the window has reached: the pixel just in,
  // or the blanking after a line (column width) and after the frame (row height).
  int reach_x = next_x_ - 1, reach_y = y;
  if (next_x_ == width_) {
    reach_x = width_;
    if (y == height_ - 1) reach_y = height_;
    next_x_ = 0;
    ++next_y_;
  }
  decide_until(reach_y, reach_x, decided);
}

int StreamExtractor::score_at(int x, int y) {
  if (y < 3 || y > height_ - 4) return 0;
  return score_row(y)[x];  // columns outside 3 .. width - 4 hold 0
}

void StreamExtractor::score_until(int row, int col) {
  // Scores every candidate up to (col, row) in raster order.
  while (score_row_ <= std::min(row, height_ - 4)) {
    const int last = score_row_ < row ? width_ - 4 : std::min(col, width_ - 4);
    if (last < score_col_) return;
    if (score_col_ == 3) {  // a new row takes the slot of row - 3
      // Only the corners of row - 3 left scores behind.
      uint8_t* scores = score_row(score_row_);
      for (int x : corners_of(score_row_)) scores[x] = 0;
      corners_of(score_row_).clear();
    }
    score_span(score_row_, score_col_, last);
    score_col_ = last + 1;
    if (score_col_ > width_ - 4) {
      ++score_row_;
      score_col_ = 3;
    }
  }
}

void StreamExtractor::score_span(int y, int x0, int x1) {
  const uint8_t* rows[7];
  for (int dy = -3; dy <= 3; ++dy) rows[dy + 3] = lines_.line(y + dy);
  const uint8_t *up = rows[0], *mid = rows[3], *down = rows[6];
  uint8_t* scores = score_row(y);
  std::vector<int>& corners = corners_of(y);
  const int t = threshold_;
  // The full test (9 contiguous circle pixels beyond the threshold) and, for a
  // corner, its score.
  const uint8_t* circle[16];  // circle pixel k of column x is circle[k][x]
  for (int k = 0; k < 16; ++k) circle[k] = rows[kCircle[k][1] + 3] + kCircle[k][0];
  auto corner = [&](int x) {  // x passed the full test: its score
    const int v = mid[x];
    int d[16];
    for (int k = 0; k < 16; ++k) d[k] = v - circle[k][x];
    scores[x] = static_cast<uint8_t>(fast_score_from_differences(d));
    corners.push_back(x);  // in column order: spans come in order, and so do lanes
  };
  auto full_test = [&](int x) {
    const int v = mid[x];
    uint32_t bright = 0, dark = 0;
    for (int k = 0; k < 16; ++k) {
      const int d = v - circle[k][x];
      bright |= static_cast<uint32_t>(-d > t) << k;
      dark |= static_cast<uint32_t>(d > t) << k;
    }
    if (has_arc_of_nine(bright) || has_arc_of_nine(dark)) corner(x);
  };
  // The cheap test first: any 9-pixel arc holds two of the circle pixels 0, 4,
  // 8, 12 (below, right, above, left); unless two of them are beyond the
  // threshold the same way there is no corner.
  int x = x0;
#if defined(__SSE2__)
  // 16 columns at a time: bytes biased by 0x80 compare as signed; v + t and
  // v - t saturate, so nothing is brighter than 255 or darker than 0.
  const __m128i bias = _mm_set1_epi8(static_cast<char>(0x80));
  const __m128i tv = _mm_set1_epi8(static_cast<char>(t));
  const __m128i minus_one = _mm_set1_epi8(-1);
  auto load = [&](const uint8_t* p) {
    return _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), bias);
  };
  for (; x + 15 <= x1; x += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(mid + x));
    const __m128i hi = _mm_xor_si128(_mm_adds_epu8(v, tv), bias);
    const __m128i lo = _mm_xor_si128(_mm_subs_epu8(v, tv), bias);
    const __m128i a = load(down + x), b = load(mid + x + 3), c = load(up + x),
                  d = load(mid + x - 3);
    // Each comparison is 0 or -1: the sums are minus the counts.
    const __m128i bright = _mm_add_epi8(_mm_add_epi8(_mm_cmpgt_epi8(a, hi), _mm_cmpgt_epi8(b, hi)),
                                        _mm_add_epi8(_mm_cmpgt_epi8(c, hi), _mm_cmpgt_epi8(d, hi)));
    const __m128i dark = _mm_add_epi8(_mm_add_epi8(_mm_cmpgt_epi8(lo, a), _mm_cmpgt_epi8(lo, b)),
                                      _mm_add_epi8(_mm_cmpgt_epi8(lo, c), _mm_cmpgt_epi8(lo, d)));
    const __m128i two_or_more =
        _mm_or_si128(_mm_cmpgt_epi8(minus_one, bright), _mm_cmpgt_epi8(minus_one, dark));
    if (!_mm_movemask_epi8(two_or_more)) continue;
    // The full test on the 16 columns: the longest run of circle pixels
    // beyond the threshold, counted around the circle and 9 past its end
    // (a run that wraps); 9 or more is a corner.
    __m128i run_bright = _mm_setzero_si128(), run_dark = run_bright;
    __m128i longest_bright = run_bright, longest_dark = run_bright;
    __m128i beyond_bright[16], beyond_dark[16];
    for (int k = 0; k < 16; ++k) {
      const __m128i p = load(circle[k] + x);
      beyond_bright[k] = _mm_cmpgt_epi8(p, hi);
      beyond_dark[k] = _mm_cmpgt_epi8(lo, p);
    }
    for (int k = 0; k < 25; ++k) {
      // A lane's run grows by one where the pixel is beyond (mask -1) and restarts elsewhere.
      run_bright =
          _mm_and_si128(_mm_sub_epi8(run_bright, beyond_bright[k & 15]), beyond_bright[k & 15]);
      run_dark = _mm_and_si128(_mm_sub_epi8(run_dark, beyond_dark[k & 15]), beyond_dark[k & 15]);
      longest_bright = _mm_max_epu8(longest_bright, run_bright);
      longest_dark = _mm_max_epu8(longest_dark, run_dark);
    }
    const __m128i eight = _mm_set1_epi8(8);
    const __m128i is_corner =
        _mm_or_si128(_mm_cmpgt_epi8(longest_bright, eight), _mm_cmpgt_epi8(longest_dark, eight));
    for (auto mask = static_cast<unsigned>(_mm_movemask_epi8(is_corner)); mask; mask &= mask - 1)
      corner(x + __builtin_ctz(mask));
  }
#endif
  for (; x <= x1; ++x) {
    const int v = mid[x], hi = v + t, lo = v - t;
    const int p[4] = {down[x], mid[x + 3], up[x], mid[x - 3]};
    int bright = 0, dark = 0;
    for (int q : p) {
      bright += q > hi;
      dark += q < lo;
    }
    if (bright >= 2 || dark >= 2) full_test(x);
  }
}

void StreamExtractor::decide_until(int row, int col, std::vector<Feature>& decided) {
  while (decide_row_ <= height_ - 4) {
    const int at_row = decide_row_ + kReach;
    if (at_row > row) return;
    const int last = at_row < row ? width_ - 4 : std::min(col - kReach, width_ - 4);
    if (last < decide_col_) return;
    decide_span(decide_row_, decide_col_, last, decided);
    decide_col_ = last + 1;
    if (decide_col_ > width_ - 4) {
      ++decide_row_;
      decide_col_ = 3;
    }
  }
}

void StreamExtractor::decide_span(int y, int x0, int x1, std::vector<Feature>& decided) {
  // NMS compares with the scores of the row below, up to the next column.
  score_until(y + 1, x1 + 1);
  const std::vector<int>& corners = corners_of(y);
  for (auto it = std::lower_bound(corners.begin(), corners.end(), x0);
       it != corners.end() && *it <= x1; ++it) {
    const int x = *it, s = score_row(y)[x];
    bool greatest = true;
    for (int dy = -1; dy <= 1 && nms_ && greatest; ++dy)
      for (int dx = -1; dx <= 1 && greatest; ++dx)
        if ((dx || dy) && score_at(x + dx, y + dy) >= s) greatest = false;
    if (greatest) decided.push_back({x, y, s, lines_.describe(x, y)});
  }
}

}  // namespace fast_brief
