#include "ground_truth.h"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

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
    char name[32];
    std::snprintf(name, sizeof name, "%06llu.png", static_cast<unsigned long long>(frame));
    std::unique_lock<std::mutex> lock(depth_mutex_);
    if (!depth_error_.empty()) throw std::runtime_error(depth_error_);
    if (!depth_writer_.joinable()) {
      std::filesystem::create_directories(dir_ / "depth");
      depth_writer_ = std::thread([this] { write_depth_images(); });
    }
    depth_changed_.wait(lock, [this] { return depth_queue_.size() < kDepthQueue; });
    depth_queue_.push_back({(dir_ / "depth" / name).string(), f.depth});
    depth_changed_.notify_all();
  }
}

void GroundTruthRecorder::write_depth_images() {
  std::unique_lock<std::mutex> lock(depth_mutex_);
  for (;;) {
    depth_changed_.wait(lock, [this] { return depth_stop_ || !depth_queue_.empty(); });
    if (depth_queue_.empty()) return;  // stopped, and nothing left to write
    DepthImage image = std::move(depth_queue_.front());
    depth_queue_.pop_front();
    depth_busy_ = true;
    lock.unlock();
    bool written = false;
    try {
      written = cv::imwrite(image.path, image.depth);
    } catch (const cv::Exception&) {
      written = false;  // reported as one that returned false
    }
    lock.lock();
    depth_busy_ = false;
    if (!written && depth_error_.empty()) depth_error_ = image.path + ": cannot write";
    depth_changed_.notify_all();
  }
}

void GroundTruthRecorder::wait_for_depth_images() {
  std::unique_lock<std::mutex> lock(depth_mutex_);
  depth_changed_.wait(lock, [this] { return depth_queue_.empty() && !depth_busy_; });
  if (!depth_error_.empty()) throw std::runtime_error(depth_error_);
}

GroundTruthRecorder::~GroundTruthRecorder() {
  {
    std::lock_guard<std::mutex> lock(depth_mutex_);
    depth_stop_ = true;
  }
  depth_changed_.notify_all();
  if (depth_writer_.joinable()) depth_writer_.join();
}

void GroundTruthRecorder::finish(const std::optional<PinholeIntrinsics>& k) {
  if (dir_.empty()) return;
  wait_for_depth_images();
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
