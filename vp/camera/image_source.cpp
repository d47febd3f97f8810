#include "image_source.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "synthetic_scene.h"
#include "vp/kernel/random.h"

namespace vp {

namespace fs = std::filesystem;

cv::Mat fit_to_camera(const cv::Mat& grey, const CameraConfig& c, const std::string& origin) {
  const int w = static_cast<int>(c.width), h = static_cast<int>(c.height);
  if (grey.cols == w && grey.rows == h) return grey;
  const std::string sizes = std::to_string(grey.cols) + "x" + std::to_string(grey.rows) +
                            ", the camera is " + std::to_string(w) + "x" + std::to_string(h);
  if (c.source.size_policy == "resize") {
    cv::Mat out;
    cv::resize(grey, out, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    return out;
  }
  if (c.source.size_policy == "crop") {
    if (grey.cols < w || grey.rows < h)
      throw std::runtime_error(origin + ": image is " + sizes + ": too small to crop");
    return grey(cv::Rect((grey.cols - w) / 2, (grey.rows - h) / 2, w, h)).clone();
  }
  throw std::runtime_error(origin + ": image is " + sizes +
                           " (camera.source.size_policy: error; resize or crop would fit it)");
}

namespace {

cv::Mat read_grey(const std::string& path) {
  // The conversion the platform promises: exactly what IMREAD_GRAYSCALE does.
  cv::Mat grey = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (grey.empty()) {
    std::error_code ec;
    throw std::runtime_error(
        path + (fs::exists(path, ec) ? ": not a readable image" : ": image file not found"));
  }
  return grey;
}

// The embedded default: renders the scene along the trajectory at each
// frame's start time (a global shutter), with seeded noise.
class SyntheticSource : public ImageSource {
 public:
  SyntheticSource(const CameraConfig& c, uint64_t seed)
      : config_(c),
        scene_(c.source.scene, seed),
        trajectory_(c.source.trajectory, c.source.speed_mps, seed),
        intrinsics_(PinholeIntrinsics::from_fov(static_cast<int>(c.width),
                                                static_cast<int>(c.height), c.source.fov_deg)),
        seed_(seed) {}

  SourceFrame frame(uint64_t n, double start_s) override {
    SourceFrame f;
    f.stamp = start_s;
    f.pose = trajectory_.at(start_s);
    scene_.render(*f.pose, intrinsics_, f.grey, f.depth);
    if (config_.source.blur_sigma > 0)
      cv::GaussianBlur(f.grey, f.grey, cv::Size(), config_.source.blur_sigma);
    if (config_.source.noise_sigma > 0) add_noise(f.grey, n);
    return f;
  }
  std::optional<uint64_t> count() const override { return std::nullopt; }
  std::optional<PinholeIntrinsics> intrinsics() const override { return intrinsics_; }

 private:
  void add_noise(cv::Mat& grey, uint64_t n) const {
    // Box-Muller on the platform's own generator: the same on every run.
    Random random(seed_, "camera/noise/" + std::to_string(n));
    const double sigma = config_.source.noise_sigma;
    for (int y = 0; y < grey.rows; ++y) {
      auto* p = grey.ptr<uint8_t>(y);
      for (int x = 0; x < grey.cols; ++x) {
        const double u1 = 1.0 - random.uniform(), u2 = random.uniform();
        const double g = std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * CV_PI * u2);
        p[x] = cv::saturate_cast<uint8_t>(std::lround(p[x] + sigma * g));
      }
    }
  }

  CameraConfig config_;
  SyntheticScene scene_;
  Trajectory trajectory_;
  PinholeIntrinsics intrinsics_;
  uint64_t seed_;
};

// Images of a folder in name order (PNG, JPEG, PGM/PPM); no ground truth.
class FolderSource : public ImageSource {
 public:
  FolderSource(const CameraConfig& c, const std::string& dir) : config_(c) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a folder");
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::string ext = entry.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(),
                     [](unsigned char ch) { return std::tolower(ch); });
      if (entry.is_regular_file() &&
          (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm" || ext == ".ppm"))
        files_.push_back(entry.path().string());
    }
    std::sort(files_.begin(), files_.end());
    if (files_.empty()) throw std::runtime_error(dir + ": no PNG, JPEG or PGM images");
  }
  SourceFrame frame(uint64_t n, double start_s) override {
    if (n >= files_.size()) throw std::out_of_range("no frame " + std::to_string(n));
    SourceFrame f;
    f.origin = files_[n];
    f.grey = fit_to_camera(read_grey(f.origin), config_, f.origin);
    f.stamp = start_s;
    return f;
  }
  std::optional<uint64_t> count() const override { return files_.size(); }

 private:
  CameraConfig config_;
  std::vector<std::string> files_;
};

}  // namespace

std::unique_ptr<ImageSource> make_image_source(const CameraConfig& c,
                                               const std::string& scenario_dir, uint64_t seed) {
  const std::string& kind = c.source.kind;
  if (kind == "synthetic") return std::make_unique<SyntheticSource>(c, seed);
  fs::path path(c.source.path);
  if (path.is_relative()) path = fs::path(scenario_dir) / path;
  const std::string root = path.lexically_normal().string();
  if (kind == "folder") return std::make_unique<FolderSource>(c, root);
  throw std::runtime_error("camera.source.kind: '" + kind + "' is not available yet");
}

}  // namespace vp
