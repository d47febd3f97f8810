#include "ground_truth.h"

#include <cstdio>
#include <stdexcept>

#include "png_writer.h"
#include "vp/kernel/files.h"

namespace vp {

std::string stamp_text(double stamp, const std::string& data_set_text) {
  if (!data_set_text.empty()) return data_set_text;
  char text[64];
  std::snprintf(text, sizeof text, "%.9f", stamp);
  return text;
}

void GroundTruthRecorder::record(uint64_t frame, const SourceFrame& f) {
  if (keep_frames_) frames_[frame] = {f.stamp, stamp_text(f.stamp, f.stamp_text), f.pose};
  if (dir_.empty()) return;
  if (f.pose) {
    const cv::Vec4d q = quaternion_of(f.pose->R);
    char line[256];
    std::snprintf(line, sizeof line, "%s %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n",
                  stamp_text(f.stamp, f.stamp_text).c_str(), f.pose->t[0], f.pose->t[1],
                  f.pose->t[2], q[0], q[1], q[2], q[3]);
    poses_ += line;
  }
  if (write_depth_ && !f.depth.empty()) {
    if (const std::string e = depth_error(); !e.empty()) throw std::runtime_error(e);
    if (!depth_directory_) {
      std::filesystem::create_directories(dir_ / "depth");
      depth_directory_ = true;
    }
    char name[32];
    std::snprintf(name, sizeof name, "%06llu.png", static_cast<unsigned long long>(frame));
    depth_writer_.push({(dir_ / "depth" / name).string(), f.depth});
  }
}

void GroundTruthRecorder::write_depth_image(DepthImage& d) {
  const bool written = write_png(d.path, d.depth);
  std::lock_guard<std::mutex> lock(error_mutex_);
  if (!written && depth_error_.empty()) depth_error_ = d.path + ": cannot write";
}

std::string GroundTruthRecorder::depth_error() const {
  std::lock_guard<std::mutex> lock(error_mutex_);
  return depth_error_;
}

void GroundTruthRecorder::finish(const std::optional<PinholeIntrinsics>& k) {
  if (dir_.empty()) return;
  depth_writer_.drain();
  if (const std::string e = depth_error(); !e.empty()) throw std::runtime_error(e);
  if (!poses_.empty()) {
    write_text_file(
        dir_ / "groundtruth.tum",
        "# ground truth: timestamp tx ty tz qx qy qz qw (camera to world, metres)\n" + poses_);
  }
  if (k) {
    char text[512];
    std::snprintf(text, sizeof text,
                  "# pinhole intrinsics (OpenCV convention: pixel centres at integer "
                  "coordinates, no distortion)\nwidth: %d\nheight: %d\nfx: %.9f\nfy: %.9f\n"
                  "cx: %.9f\ncy: %.9f\ndistortion: [0, 0, 0, 0, 0]\ndepth_scale: 5000\n",
                  k->width, k->height, k->fx, k->fy, k->cx, k->cy);
    write_text_file(dir_ / "intrinsics.yaml", text);
  }
}

}  // namespace vp
