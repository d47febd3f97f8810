// PNG files written with libpng the way OpenCV's imwrite writes them by
// default (compression level 1, the Sub filter, zlib's RLE strategy): the
// same bytes as cv::imwrite(path, image), without loading imgcodecs (see
// image_codecs.h) in a run that writes PNGs but reads no image.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace vp {

// One-channel 8- or 16-bit `image` to `path`; false if the file cannot be
// written (or the image is of another type).
bool write_png(const std::string& path, const cv::Mat& image);

}  // namespace vp
