// The synthetic VGA frame the vision benchmarks share (room_box, circle at 0.5 s).
#pragma once

#include <opencv2/core.hpp>

#include "ip/fast_brief/core.h"
#include "tests/support/image_view.h"
#include "vp/camera/synthetic_scene.h"

namespace bench {

inline const cv::Mat& synthetic_vga_frame() {
  static const cv::Mat grey = [] {
    cv::Mat g, depth;
    vp::SyntheticScene("room_box", 1)
        .render(vp::Trajectory("circle", 0.5, 1).at(0.5),
                vp::PinholeIntrinsics::from_fov(640, 480, 60), g, depth);
    return g;
  }();
  return grey;
}

using test::view;

}  // namespace bench
