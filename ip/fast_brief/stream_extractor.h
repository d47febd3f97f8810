// The FAST + BRIEF datapath as the IP runs it on the pixel stream (plain C++,
// no SystemC): 8 line buffers plus the current line hold the 9 x 9 window,
// FAST scores of three rows feed the 3 x 3 non-maximum suppression, and the
// centre (x, y) is decided when the window's bottom-right pixel (x + 4, y + 4)
// has arrived. For the last centre column and row that position lies in the
// blanking (column `width`, row `height`): the window then repeats the edge
// pixels, so those centres are decided once the line (or frame) has ended.
// The decisions are the core's: the same corners as detect(), the same
// descriptors as brief(), in raster order.
#pragma once

#include <cstdint>
#include <vector>

#include "core.h"
#include "line_buffers.h"

namespace fast_brief {

struct Feature {
  int x, y;
  int score;
  Descriptor descriptor;
};

class StreamExtractor {
 public:
  static constexpr int kReach = 4;  // a centre is decided at pixel (x + 4, y + 4)

  StreamExtractor(int width, int height);

  // Starts a frame with these settings (threshold 0..255).
  void start_frame(int threshold, bool nms);
  // The next `count` pixels of line `y`, from column `first` (pixels arrive in
  // raster order). Appends the features decided once they are in: those whose
  // decision pixel (x + 4, y + 4) has arrived, or lies in the blanking after
  // the last pixel received.
  void push(int y, int first, const uint8_t* pixels, int count, std::vector<Feature>& decided);
  // Every centre of the frame has been decided (its last pixel has arrived).
  bool frame_done() const { return decide_row_ > height_ - 4; }

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  uint8_t* score_row(int y) { return &scores_[static_cast<size_t>(y % 3) * width_]; }
  std::vector<int>& corners_of(int y) { return corner_columns_[static_cast<size_t>(y % 3)]; }
  int score_at(int x, int y);  // 0 outside the candidate area and for non-corners
  void score_until(int row, int col);
  void score_span(int y, int x0, int x1);
  void decide_until(int row, int col, std::vector<Feature>& decided);
  void decide_span(int y, int x0, int x1, std::vector<Feature>& decided);

  int width_, height_;
  int threshold_ = 20;
  bool nms_ = true;
  LineBuffers lines_;                             // the 9 x 9 window's lines
  std::vector<uint8_t> scores_;                   // 3 x width, row y in slot y % 3 (0: no corner)
  std::vector<std::vector<int>> corner_columns_;  // the corners of those rows, by column
  int next_x_ = 0, next_y_ = 0;                   // the next pixel expected
  int score_row_ = 3, score_col_ = 3;             // the next candidate to score
  int decide_row_ = 3, decide_col_ = 3;           // the next centre to decide
};

}  // namespace fast_brief
