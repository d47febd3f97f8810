// Image files read (PNG, JPEG, ... through OpenCV's imgcodecs) from a module
// loaded when the first image is read (PNGs are written by png_writer.h). Linked into
// the executable, imgcodecs brings GDAL, GDCM, HDF5 and a hundred more
// libraries whose loading and static initialisation cost every slamvp
// process about 100 ms and 44 MB before main — paid by each point of a
// sweep and each run that reads no image at all. The module
// (libslamvp_image_codecs.so) sits beside the executable in the build tree,
// in LIBDIR/slamvp when installed.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace vp {

// Loads the module (once; any thread). Throws std::runtime_error naming the
// module and the loader's reason if it cannot.
void load_image_codecs();
// cv::imread(path, flags) (flags: cv::IMREAD_*): an empty Mat when the file
// cannot be read or decoded, as imread.
cv::Mat read_image(const std::string& path, int flags);

}  // namespace vp
