// What the image-codecs module (image_codecs_module.cpp) exports and the
// platform (image_codecs.cpp) looks up: one C entry point returning this
// table. `version` changes whenever the table does.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace vp {

struct ImageCodecsTable {
  int version;
  cv::Mat (*read)(const std::string& path, int flags);
};
constexpr int kImageCodecsVersion = 1;

}  // namespace vp

extern "C" {
using SlamvpImageCodecsEntry = const vp::ImageCodecsTable* (*)();
}
#define SLAMVP_IMAGE_CODECS_ENTRY "slamvp_image_codecs"
