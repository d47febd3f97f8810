#include "stream_correlator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace correlator {

StreamCorrelator::StreamCorrelator(int width, int height)
    : lines_(width, height),
      best_(std::make_unique<BestMatches>(std::vector<Slot>{}, width, height)) {}

void StreamCorrelator::start_frame(const std::vector<Slot>& slots) {
  best_ = std::make_unique<BestMatches>(slots, lines_.width(), lines_.height());
  next_x_ = next_y_ = 0;
  row_ = col_ = 0;
  spans_row_ = -1;
}

void StreamCorrelator::push(int y, int first, const uint8_t* pixels, int count) {
  if (y != next_y_ || first != next_x_ || count < 0 || first + count > lines_.width())
    throw std::logic_error("correlator: pixels out of raster order (line " + std::to_string(y) +
                           ", column " + std::to_string(first) + ")");
  if (count == 0) return;
  lines_.store(y, first, pixels, count);
  next_x_ = first + count;
  int reach_x = next_x_ - 1, reach_y = y;
  if (next_x_ == lines_.width()) {
    // The blanking after the line (and after the frame) completes the
    // windows of the last columns (and lines).
    reach_x = lines_.width() + kReach - 1;
    if (y == lines_.height() - 1) reach_y = lines_.height() + kReach - 1;
    next_x_ = 0;
    ++next_y_;
  }
  decide_until(reach_y, reach_x);
}

void StreamCorrelator::decide_until(int row, int col) {
  const int width = lines_.width();
  while (row_ < lines_.height()) {
    const int at_row = row_ + kReach;
    if (at_row > row) return;
    const int last = at_row < row ? width - 1 : std::min(col - kReach, width - 1);
    if (last < col_) return;
    if (spans_row_ != row_) {
      spans_ = best_->spans(row_);
      spans_row_ = row_;
    }
    for (const auto& [x0, x1] : spans_) {
      const int from = std::max(x0, col_), to = std::min(x1, last);
      if (to < from) continue;
      run_.resize(static_cast<size_t>(to - from + 1));
      lines_.describe_run(from, to - from + 1, row_, run_.data());
      for (int x = from; x <= to; ++x) best_->offer(x, row_, run_[static_cast<size_t>(x - from)]);
    }
    col_ = last + 1;
    if (col_ > width - 1) {
      ++row_;
      col_ = 0;
    }
  }
}

}  // namespace correlator
