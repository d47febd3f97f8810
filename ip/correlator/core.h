// The BRIEF correlator (seed 001, ../shared/ALGORITHMS.md) as plain C++: for
// one frame and N slots, each a 128-bit descriptor and a search window, the
// smallest Hamming distance between the slot's descriptor and the BRIEF
// descriptor (ip/fast_brief's definition) of every pixel in the window, and
// where it is; ties go to the first pixel in raster order (ours). The
// reference for the IP's stream model and the firmware's twin.
#pragma once

#include <cstdint>
#include <vector>

#include "ip/fast_brief/core.h"

namespace correlator {

// Inclusive pixel bounds; empty when x0 > x1 or y0 > y1.
struct Window {
  int x0, y0, x1, y1;
  bool empty() const { return x0 > x1 || y0 > y1; }
  bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

struct Slot {
  fast_brief::Descriptor descriptor{};
  Window window{0, 0, -1, -1};
  bool enabled = false;
};

struct Result {
  bool valid = false;  // an enabled slot whose window holds at least one pixel of the image
  int distance = 0;    // 0 .. 128
  int x = 0, y = 0;
  bool operator==(const Result& o) const {
    return valid == o.valid && distance == o.distance && x == o.x && y == o.y;
  }
};

int hamming(const fast_brief::Descriptor& a, const fast_brief::Descriptor& b);

// The window cut to the image.
Window clip(const Window& w, int width, int height);

// One result per slot. Each pixel's descriptor is computed once, and only
// where some enabled window needs it.
std::vector<Result> correlate(const fast_brief::ImageView& image, const std::vector<Slot>& slots);

// The per-row step shared with the stream model: the pixels [x0, x1] of row
// y (whose descriptors are `descriptor(x)`) update each slot's best match.
class BestMatches {
 public:
  explicit BestMatches(const std::vector<Slot>& slots, int width, int height);
  // The columns of row y that some enabled window needs, as merged spans.
  const std::vector<std::pair<int, int>>& spans(int y);
  // Updates every slot whose window holds pixel (x, y) with that pixel's descriptor.
  void offer(int x, int y, const fast_brief::Descriptor& d);
  const std::vector<Result>& results() const { return results_; }
  const std::vector<Window>& windows() const { return windows_; }  // clipped

 private:
  std::vector<Slot> slots_;
  std::vector<Window> windows_;
  std::vector<Result> results_;
  std::vector<int> active_;  // slots whose window holds the row being offered
  int active_row_ = -1;
  std::vector<std::pair<int, int>> spans_;
};

}  // namespace correlator
