// The correlator's datapath on the pixel stream (plain C++): the line
// buffers of ip/fast_brief hold the 9 x 9 window; the descriptor of pixel
// (x, y) is formed when raster position (x + 4, y + 4) has arrived (the
// blanking included: columns width .. width + 3 and lines height ..
// height + 3 repeat the edge pixels), and goes to every slot whose window
// holds the pixel. Results equal correlate()'s.
#pragma once

#include <memory>
#include <vector>

#include "core.h"
#include "ip/fast_brief/line_buffers.h"

namespace correlator {

class StreamCorrelator {
 public:
  static constexpr int kReach = 4;

  StreamCorrelator(int width, int height);

  void start_frame(const std::vector<Slot>& slots);
  // The next `count` pixels of line y from column `first`, in raster order.
  void push(int y, int first, const uint8_t* pixels, int count);
  bool frame_done() const { return row_ >= lines_.height(); }
  const std::vector<Result>& results() const { return best_->results(); }
  const std::vector<Window>& windows() const { return best_->windows(); }

 private:
  void decide_until(int row, int col);

  fast_brief::LineBuffers lines_;
  std::unique_ptr<BestMatches> best_;
  int next_x_ = 0, next_y_ = 0;
  int row_ = 0, col_ = 0;  // the next pixel whose descriptor is formed
  int spans_row_ = -1;
  std::vector<fast_brief::Descriptor> run_;  // descriptors of one span, reused
  std::vector<std::pair<int, int>> spans_;
};

}  // namespace correlator
