// Active search: a landmark's search window is the bounding box
// of its n-sigma innovation ellipse {d : d^T S^-1 d <= n^2} around the
// predicted pixel, which is exactly +-n sqrt(S_xx) by +-n sqrt(S_yy); capped
// at `max_half` pixels each way (a landmark so uncertain is not worth a
// correlator's whole frame), rounded outwards to whole pixels and clipped
// to the image. A window with nothing left inside the image is not valid:
// the landmark is not searched this frame.
#pragma once

#include "geometry.h"

namespace slam {

struct SearchWindow {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive pixel bounds
  bool valid() const { return x1 >= x0 && y1 >= y0; }
  int width() const { return valid() ? x1 - x0 + 1 : 0; }
  int height() const { return valid() ? y1 - y0 + 1 : 0; }
};

SearchWindow search_window(const Vec2& predicted, const Mat2& S, double n_sigma, int width,
                           int height, int max_half);

}  // namespace slam
