// Where the camera's images come from (camera.source): each frame as 8-bit
// grey at the camera's size, with its ground truth when the source has one.
// No SystemC here: sources are plain C++ and OpenCV, usable by tools.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "geometry.h"
#include "vp/camera/camera_config.h"

namespace vp {

struct SourceFrame {
  cv::Mat grey;              // CV_8UC1, camera width x height
  cv::Mat depth;             // CV_16UC1 (5000 per metre) or empty
  std::optional<Pose> pose;  // ground truth, camera to world
  double stamp = 0;          // seconds: the data set's timestamp, or the frame's start time
  // The data set's timestamp in seconds as written in it (all its digits:
  // EuRoC's nanoseconds do not fit a double); empty: print `stamp`.
  std::string stamp_text;
  std::string origin;  // the file it came from ("" when rendered)
};

class ImageSource {
 public:
  virtual ~ImageSource() = default;
  // Frame n, which the camera starts at `start_s` seconds. Throws
  // std::runtime_error naming the file and what is wrong.
  virtual SourceFrame frame(uint64_t n, double start_s) = 0;
  // How many frames there are (nullopt: unbounded).
  virtual std::optional<uint64_t> count() const = 0;
  // The camera model, when the source knows it.
  virtual std::optional<PinholeIntrinsics> intrinsics() const { return std::nullopt; }
  // Whether frames carry depth where the source has it (the default). A run
  // that reads none (no depth VDMA, no run.dump_depth) sets false before the
  // first frame: no depth is rendered or decoded, and frames' depth is empty.
  void provide_depth(bool provide) { provide_depth_ = provide; }

 protected:
  bool provide_depth_ = true;
};

// The source a scenario's camera.source names. `scenario_dir` resolves a
// relative path; `seed` is run.seed. Throws std::runtime_error for a missing
// or malformed data set (naming the file).
std::unique_ptr<ImageSource> make_image_source(const CameraConfig& camera,
                                               const std::string& scenario_dir, uint64_t seed);

// Applies camera.source.size_policy to an image read from `origin`: the
// camera's size as it is, resized (INTER_AREA) or centre-cropped, or an error
// naming the file and both sizes.
cv::Mat fit_to_camera(const cv::Mat& grey, const CameraConfig& camera, const std::string& origin);

// The intrinsics of a source's images (k.width x k.height) as the camera
// streams them after size_policy: resize scales focal lengths and moves the
// principal point with the pixel centres (x' = (x + 0.5) * w / W - 0.5, the
// mapping cv::resize uses); crop shifts it by the crop's offset.
PinholeIntrinsics fit_intrinsics(const PinholeIntrinsics& k, const CameraConfig& camera);

}  // namespace vp
