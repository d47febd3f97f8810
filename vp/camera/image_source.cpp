#include "image_source.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "image_codecs.h"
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

PinholeIntrinsics fit_intrinsics(const PinholeIntrinsics& k, const CameraConfig& c) {
  const int w = static_cast<int>(c.width), h = static_cast<int>(c.height);
  const bool fitted = c.source.size_policy == "resize" || c.source.size_policy == "crop";
  if (!fitted || k.width <= 0 || k.height <= 0 || (k.width == w && k.height == h)) return k;
  PinholeIntrinsics out = k;
  out.width = w;
  out.height = h;
  if (c.source.size_policy == "resize") {
    const double sx = static_cast<double>(w) / k.width, sy = static_cast<double>(h) / k.height;
    out.fx = k.fx * sx;
    out.fy = k.fy * sy;
    out.cx = (k.cx + 0.5) * sx - 0.5;
    out.cy = (k.cy + 0.5) * sy - 0.5;
  } else if (c.source.size_policy == "crop") {
    out.cx = k.cx - (k.width - w) / 2;  // the offsets fit_to_camera crops at
    out.cy = k.cy - (k.height - h) / 2;
  }
  return out;
}

namespace {

bool is_image_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm" || ext == ".ppm";
}

// libpng prints its own "libpng error: Read Error" to stderr beside the one
// line we report (OpenCV offers no hook for it): the decoders run with
// stderr on /dev/null, and the failure is ours to name.
cv::Mat imread_quietly(const std::string& path, int flags) {
  load_image_codecs();  // a module that cannot load is named, not taken for a bad image
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (saved >= 0 && null_fd >= 0) ::dup2(null_fd, STDERR_FILENO);
  if (null_fd >= 0) ::close(null_fd);
  cv::Mat image;
  try {
    image = read_image(path, flags);
  } catch (...) {
    image.release();
  }
  if (saved >= 0) {
    ::dup2(saved, STDERR_FILENO);
    ::close(saved);
  }
  return image;
}

cv::Mat read_grey(const std::string& path) {
  // The conversion the platform promises: exactly what IMREAD_GRAYSCALE does.
  cv::Mat grey = imread_quietly(path, cv::IMREAD_GRAYSCALE);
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
    if (provide_depth_)
      scene_.render(*f.pose, intrinsics_, f.grey, f.depth);
    else
      scene_.render_grey(*f.pose, intrinsics_, f.grey);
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
      if (entry.is_regular_file() && is_image_file(entry.path()))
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

// --- data sets -------------------------------------------------------------------------

// A line-oriented text file: its lines with their numbers, comments (#) and
// blank lines skipped, commas read as spaces (EuRoC's CSV).
struct TextLine {
  size_t number;
  std::vector<std::string> fields;
};

std::vector<TextLine> read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<TextLine> out;
  std::string line;
  for (size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    TextLine t{number, {}};
    for (std::string f; fields >> f;) t.fields.push_back(f);
    out.push_back(std::move(t));
  }
  return out;
}

double number_at(const std::string& path, const TextLine& line, size_t i) {
  if (i >= line.fields.size())
    throw std::runtime_error(path + ":" + std::to_string(line.number) + ": expected at least " +
                             std::to_string(i + 1) + " fields");
  try {
    size_t used = 0;
    const double v = std::stod(line.fields[i], &used);
    if (used == line.fields[i].size()) return v;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(path + ":" + std::to_string(line.number) + ": field " +
                           std::to_string(i + 1) + " '" + line.fields[i] + "' is not a number");
}

// Timestamped poses; a frame takes the nearest within `tolerance` seconds
// (TUM's associate.py rule, max difference 0.02 s).
class PoseTrack {
 public:
  void add(double stamp, const Pose& pose) { poses_.emplace_back(stamp, pose); }
  void sort() {
    std::sort(poses_.begin(), poses_.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  std::optional<Pose> near(double stamp, double tolerance = 0.02) const {
    auto it = std::lower_bound(poses_.begin(), poses_.end(), stamp,
                               [](const auto& p, double s) { return p.first < s; });
    std::optional<Pose> best;
    double best_gap = tolerance;
    for (auto c : {it, it == poses_.begin() ? it : it - 1}) {
      if (c == poses_.end()) continue;
      const double gap = std::abs(c->first - stamp);
      if (gap <= best_gap) {
        best_gap = gap;
        best = c->second;
      }
    }
    return best;
  }
  bool empty() const { return poses_.empty(); }

 private:
  std::vector<std::pair<double, Pose>> poses_;
};

Pose pose_from_tum(const std::string& path, const TextLine& l, size_t first) {
  Pose p;
  p.t = {number_at(path, l, first), number_at(path, l, first + 1), number_at(path, l, first + 2)};
  const cv::Vec4d q(number_at(path, l, first + 3), number_at(path, l, first + 4),
                    number_at(path, l, first + 5), number_at(path, l, first + 6));
  if (cv::norm(q) < 1e-9)
    throw std::runtime_error(path + ":" + std::to_string(l.number) + ": zero quaternion");
  p.R = rotation_of(q);
  return p;
}

// A timestamp in integer nanoseconds written as seconds with all nine
// decimals ("1403636579763555584" -> "1403636579.763555584").
std::string nanoseconds_as_seconds(const std::string& path, const TextLine& l, size_t i) {
  const std::string& ns = l.fields.at(i);
  if (ns.empty() || ns.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error(path + ":" + std::to_string(l.number) + ": field " +
                             std::to_string(i + 1) + " '" + ns +
                             "' is not a timestamp in nanoseconds");
  const std::string padded = std::string(ns.size() < 10 ? 10 - ns.size() : 0, '0') + ns;
  return padded.substr(0, padded.size() - 9) + "." + padded.substr(padded.size() - 9);
}

struct DatasetImage {
  double stamp;
  std::string stamp_text;
  std::string file;
  std::optional<Pose> pose;
  std::string depth_file;
};

// The common part of the data-set readers: a list of images, each with a
// timestamp and perhaps a pose and a depth image.
class DatasetSource : public ImageSource {
 public:
  DatasetSource(const CameraConfig& c, std::vector<DatasetImage> images, std::string what,
                std::optional<PinholeIntrinsics> intrinsics = std::nullopt)
      : config_(c), images_(std::move(images)), intrinsics_(intrinsics) {
    if (images_.empty()) throw std::runtime_error(what + ": no images listed");
  }
  SourceFrame frame(uint64_t n, double) override {
    if (n >= images_.size()) throw std::out_of_range("no frame " + std::to_string(n));
    const DatasetImage& d = images_[n];
    SourceFrame f;
    f.origin = d.file;
    f.grey = fit_to_camera(read_grey(d.file), config_, d.file);
    f.stamp = d.stamp;
    f.stamp_text = d.stamp_text;
    f.pose = d.pose;
    if (provide_depth_ && !d.depth_file.empty()) {
      f.depth = imread_quietly(d.depth_file, cv::IMREAD_ANYDEPTH);
      if (f.depth.empty() || f.depth.type() != CV_16UC1)
        throw std::runtime_error(d.depth_file + ": not a 16-bit depth image");
      if (f.depth.size() != f.grey.size()) f.depth.release();  // resized or cropped: no depth
    }
    return f;
  }
  std::optional<uint64_t> count() const override { return images_.size(); }
  std::optional<PinholeIntrinsics> intrinsics() const override {
    if (!intrinsics_) return std::nullopt;
    return fit_intrinsics(*intrinsics_, config_);
  }

 private:
  CameraConfig config_;
  std::vector<DatasetImage> images_;
  std::optional<PinholeIntrinsics> intrinsics_;
};

// TUM RGB-D: rgb.txt ("stamp file"), depth.txt, groundtruth.txt ("stamp tx ty tz qx qy qz qw").
std::unique_ptr<ImageSource> tum_source(const CameraConfig& c, const fs::path& root) {
  const std::string rgb = (root / "rgb.txt").string();
  PoseTrack truth;
  const fs::path gt = root / "groundtruth.txt";
  if (fs::exists(gt)) {
    for (const TextLine& l : read_table(gt.string()))
      truth.add(number_at(gt.string(), l, 0), pose_from_tum(gt.string(), l, 1));
    truth.sort();
  }
  std::vector<std::pair<double, std::string>> depths;
  const fs::path depth = root / "depth.txt";
  if (fs::exists(depth)) {
    for (const TextLine& l : read_table(depth.string()))
      depths.emplace_back(number_at(depth.string(), l, 0), (root / l.fields.at(1)).string());
    std::sort(depths.begin(), depths.end());
  }
  std::vector<DatasetImage> images;
  for (const TextLine& l : read_table(rgb)) {
    DatasetImage d;
    d.stamp = number_at(rgb, l, 0);
    d.stamp_text = l.fields[0];
    if (l.fields.size() < 2)
      throw std::runtime_error(rgb + ":" + std::to_string(l.number) + ": no file name");
    d.file = (root / l.fields[1]).string();
    d.pose = truth.near(d.stamp);
    double best = 0.02;
    for (const auto& [stamp, file] : depths) {
      if (std::abs(stamp - d.stamp) <= best) {
        best = std::abs(stamp - d.stamp);
        d.depth_file = file;
      }
    }
    images.push_back(std::move(d));
  }
  return std::make_unique<DatasetSource>(c, std::move(images), rgb);
}

// EuRoC MAV: mav0/cam0/data.csv ("stamp_ns,file"), images in mav0/cam0/data/;
// ground truth mav0/state_groundtruth_estimate0/data.csv (body pose: stamp_ns,
// p xyz, q wxyz, ...), moved to the camera with T_BS from mav0/cam0/sensor.yaml.
std::unique_ptr<ImageSource> euroc_source(const CameraConfig& c, const fs::path& root) {
  const fs::path cam = root / "mav0" / "cam0";
  const std::string list = (cam / "data.csv").string();
  cv::Matx44d body_to_camera = cv::Matx44d::eye();
  std::optional<PinholeIntrinsics> intrinsics;
  const fs::path sensor = cam / "sensor.yaml";
  if (fs::exists(sensor)) {
    cv::FileStorage fsr;
    try {
      fsr.open(sensor.string(), cv::FileStorage::READ);
    } catch (const cv::Exception& e) {
      throw std::runtime_error(sensor.string() + ": " + e.msg);
    }
    std::vector<double> t;
    fsr["T_BS"]["data"] >> t;
    if (t.size() == 16) body_to_camera = cv::Matx44d(t.data());
    std::vector<double> k, size;
    fsr["intrinsics"] >> k;
    fsr["resolution"] >> size;
    if (k.size() == 4 && size.size() == 2) {
      intrinsics = PinholeIntrinsics{
          k[0], k[1], k[2], k[3], static_cast<int>(size[0]), static_cast<int>(size[1])};
    }
  }
  PoseTrack truth;
  const fs::path gt = root / "mav0" / "state_groundtruth_estimate0" / "data.csv";
  if (fs::exists(gt)) {
    for (const TextLine& l : read_table(gt.string())) {
      const std::string g = gt.string();
      cv::Matx44d body = cv::Matx44d::eye();
      const cv::Matx33d R = rotation_of(cv::Vec4d(number_at(g, l, 5), number_at(g, l, 6),
                                                  number_at(g, l, 7), number_at(g, l, 4)));
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) body(i, j) = R(i, j);
        body(i, 3) = number_at(g, l, 1 + static_cast<size_t>(i));
      }
      const cv::Matx44d camera = body * body_to_camera;
      Pose p;
      p.R = camera.get_minor<3, 3>(0, 0);
      p.t = {camera(0, 3), camera(1, 3), camera(2, 3)};
      truth.add(number_at(g, l, 0) * 1e-9, p);
    }
    truth.sort();
  }
  std::vector<DatasetImage> images;
  for (const TextLine& l : read_table(list)) {
    DatasetImage d;
    d.stamp = number_at(list, l, 0) * 1e-9;
    d.stamp_text = nanoseconds_as_seconds(list, l, 0);
    if (l.fields.size() < 2)
      throw std::runtime_error(list + ":" + std::to_string(l.number) + ": no file name");
    d.file = (cam / "data" / l.fields[1]).string();
    d.pose = truth.near(d.stamp);
    images.push_back(std::move(d));
  }
  return std::make_unique<DatasetSource>(c, std::move(images), list, intrinsics);
}

// KITTI odometry: image_0/NNNNNN.png, times.txt (seconds), calib.txt (P0: the
// left camera's 3x4 projection), poses: poses.txt in the sequence folder or
// ../../poses/<sequence>.txt (12 numbers a line: the 3x4 camera-to-world).
std::unique_ptr<ImageSource> kitti_source(const CameraConfig& c, const fs::path& root) {
  const fs::path image_dir = root / "image_0";
  std::error_code ec;
  if (!fs::is_directory(image_dir, ec))
    throw std::runtime_error(image_dir.string() + ": not a folder");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(image_dir))
    if (e.is_regular_file() && is_image_file(e.path())) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<double> times;
  const fs::path times_file = root / "times.txt";
  if (fs::exists(times_file)) {
    for (const TextLine& l : read_table(times_file.string()))
      times.push_back(number_at(times_file.string(), l, 0));
  }
  std::vector<Pose> poses;
  fs::path poses_file = root / "poses.txt";
  if (!fs::exists(poses_file))
    poses_file = root.parent_path().parent_path() / "poses" / (root.filename().string() + ".txt");
  if (fs::exists(poses_file)) {
    const std::string pf = poses_file.string();
    for (const TextLine& l : read_table(pf)) {
      Pose p;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) p.R(i, j) = number_at(pf, l, static_cast<size_t>(4 * i + j));
        p.t[i] = number_at(pf, l, static_cast<size_t>(4 * i + 3));
      }
      poses.push_back(p);
    }
  }
  std::optional<PinholeIntrinsics> intrinsics;
  const fs::path calib = root / "calib.txt";
  if (fs::exists(calib)) {
    for (const TextLine& l : read_table(calib.string())) {
      if (l.fields.empty() || l.fields[0] != "P0:") continue;
      TextLine numbers{l.number, {l.fields.begin() + 1, l.fields.end()}};
      const std::string cf = calib.string();
      intrinsics = PinholeIntrinsics{number_at(cf, numbers, 0),
                                     number_at(cf, numbers, 5),
                                     number_at(cf, numbers, 2),
                                     number_at(cf, numbers, 6),
                                     0,
                                     0};
    }
  }
  std::vector<DatasetImage> images;
  for (size_t i = 0; i < files.size(); ++i) {
    DatasetImage d;
    d.file = files[i];
    d.stamp = i < times.size() ? times[i] : static_cast<double>(i) * 0.1;  // KITTI runs at 10 Hz
    if (i < poses.size()) d.pose = poses[i];
    images.push_back(std::move(d));
  }
  if (intrinsics && !files.empty()) {
    const cv::Mat first = read_grey(files.front());
    intrinsics->width = first.cols;
    intrinsics->height = first.rows;
  }
  return std::make_unique<DatasetSource>(c, std::move(images), image_dir.string(), intrinsics);
}

}  // namespace

std::unique_ptr<ImageSource> make_image_source(const CameraConfig& c,
                                               const std::string& scenario_dir, uint64_t seed) {
  const std::string& kind = c.source.kind;
  if (kind == "synthetic") return std::make_unique<SyntheticSource>(c, seed);
  const std::string root = source_root(c.source, scenario_dir).string();
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw std::runtime_error(root + ": not a folder");
  if (kind == "folder") return std::make_unique<FolderSource>(c, root);
  if (kind == "tum") return tum_source(c, root);
  if (kind == "euroc") return euroc_source(c, root);
  if (kind == "kitti") return kitti_source(c, root);
  throw std::runtime_error("unknown source kind '" + kind + "'");
}

}  // namespace vp
