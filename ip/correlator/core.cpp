#include "core.h"

#include <algorithm>
#include <cstring>

namespace correlator {

int hamming(const fast_brief::Descriptor& a, const fast_brief::Descriptor& b) {
  uint64_t a0, a1, b0, b1;
  std::memcpy(&a0, a.data(), 8);
  std::memcpy(&a1, a.data() + 8, 8);
  std::memcpy(&b0, b.data(), 8);
  std::memcpy(&b1, b.data() + 8, 8);
  return __builtin_popcountll(a0 ^ b0) + __builtin_popcountll(a1 ^ b1);
}

Window clip(const Window& w, int width, int height) {
  return {std::max(w.x0, 0), std::max(w.y0, 0), std::min(w.x1, width - 1),
          std::min(w.y1, height - 1)};
}

BestMatches::BestMatches(const std::vector<Slot>& slots, int width, int height)
    : slots_(slots), results_(slots.size()) {
  for (const Slot& s : slots_) {
    Window w = clip(s.window, width, height);
    if (!s.enabled) w = {0, 0, -1, -1};
    windows_.push_back(w);
  }
}

const std::vector<std::pair<int, int>>& BestMatches::spans(int y) {
  spans_.clear();
  for (const Window& w : windows_)
    if (!w.empty() && y >= w.y0 && y <= w.y1) spans_.push_back({w.x0, w.x1});
  std::sort(spans_.begin(), spans_.end());
  size_t merged = 0;
  for (size_t i = 0; i < spans_.size(); ++i) {
    if (merged && spans_[i].first <= spans_[merged - 1].second + 1)
      spans_[merged - 1].second = std::max(spans_[merged - 1].second, spans_[i].second);
    else
      spans_[merged++] = spans_[i];
  }
  spans_.resize(merged);
  return spans_;
}

void BestMatches::offer(int x, int y, const fast_brief::Descriptor& d) {
  if (y != active_row_) {
    active_.clear();
    for (size_t i = 0; i < windows_.size(); ++i)
      if (!windows_[i].empty() && y >= windows_[i].y0 && y <= windows_[i].y1)
        active_.push_back(static_cast<int>(i));
    active_row_ = y;
  }
  for (int i : active_) {
    const Window& w = windows_[static_cast<size_t>(i)];
    if (x < w.x0 || x > w.x1) continue;
    Result& r = results_[static_cast<size_t>(i)];
    const int distance = hamming(slots_[static_cast<size_t>(i)].descriptor, d);
    // Raster order: a later pixel wins only when strictly closer.
    if (!r.valid || distance < r.distance) r = {true, distance, x, y};
  }
}

std::vector<Result> correlate(const fast_brief::ImageView& image, const std::vector<Slot>& slots) {
  BestMatches best(slots, image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (const auto& [x0, x1] : best.spans(y))
      for (int x = x0; x <= x1; ++x) best.offer(x, y, fast_brief::brief(image, x, y));
  return best.results();
}

}  // namespace correlator
