// A cv::Mat as the vision cores' image view (no copy: valid while the Mat is).
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>

#include "ip/fast_brief/core.h"

namespace test {

inline fast_brief::ImageView view(const cv::Mat& m) {
  return {m.data, m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step)};
}

}  // namespace test
