#include "active_search.h"

#include <cmath>

namespace slam {

namespace {
// floor and ceil without libm (exact for |v| < 2^31).
int floor_int(double v) {
  const int i = static_cast<int>(v);
  return i > v ? i - 1 : i;
}
int ceil_int(double v) {
  const int i = static_cast<int>(v);
  return i < v ? i + 1 : i;
}
}  // namespace

SearchWindow search_window(const Vec2& predicted, const Mat2& S, double n_sigma, int width,
                           int height, int max_half) {
  SearchWindow w;
  if (!(S(0, 0) >= 0 && S(1, 1) >= 0) || !predicted.allFinite()) return w;  // not valid
  double hx = n_sigma * std::sqrt(S(0, 0)), hy = n_sigma * std::sqrt(S(1, 1));
  if (hx > max_half) hx = max_half;
  if (hy > max_half) hy = max_half;
  // Far outside the image: nothing to clip (and no int overflow).
  const double limit = 1e6;
  if (predicted.x() < -limit || predicted.x() > limit || predicted.y() < -limit ||
      predicted.y() > limit)
    return w;
  w.x0 = floor_int(predicted.x() - hx);
  w.x1 = ceil_int(predicted.x() + hx);
  w.y0 = floor_int(predicted.y() - hy);
  w.y1 = ceil_int(predicted.y() + hy);
  if (w.x0 < 0) w.x0 = 0;
  if (w.y0 < 0) w.y0 = 0;
  if (w.x1 > width - 1) w.x1 = width - 1;
  if (w.y1 > height - 1) w.y1 = height - 1;
  return w;
}

}  // namespace slam
