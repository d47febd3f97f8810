// The image-codecs module: OpenCV's imread behind the table of
// image_codecs_abi.h. Built as libslamvp_image_codecs.so (a MODULE library);
// the only code of the platform that links opencv_imgcodecs.
#include <opencv2/imgcodecs.hpp>

#include "image_codecs_abi.h"

namespace {

cv::Mat read(const std::string& path, int flags) {
  try {
    return cv::imread(path, flags);
  } catch (const cv::Exception&) {
    return cv::Mat();  // a decoder that throws: not a readable image
  }
}

const vp::ImageCodecsTable kTable{vp::kImageCodecsVersion, &read};

}  // namespace

extern "C" __attribute__((visibility("default"))) const vp::ImageCodecsTable*
slamvp_image_codecs() {
  return &kTable;
}
