// Image sources for tests that feed a camera by hand, and a camera with its
// services and ground truth ready to subscribe models to.
#pragma once

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tests/support/services.h"
#include "vp/camera/camera.h"
#include "vp/camera/ground_truth.h"
#include "vp/camera/image_source.h"

namespace test {

// Frame n is images[n % size] (one image: every frame the same); unbounded
// unless `frames` says how many there are.
class ImageList : public vp::ImageSource {
 public:
  explicit ImageList(std::vector<cv::Mat> images, std::optional<uint64_t> frames = std::nullopt)
      : images_(std::move(images)), frames_(frames) {}
  explicit ImageList(cv::Mat image) : ImageList(std::vector<cv::Mat>{std::move(image)}) {}
  vp::SourceFrame frame(uint64_t n, double start_s) override {
    vp::SourceFrame f;
    f.grey = images_[n % images_.size()].clone();
    f.stamp = start_s;
    return f;
  }
  std::optional<uint64_t> count() const override { return frames_; }

 private:
  std::vector<cv::Mat> images_;
  std::optional<uint64_t> frames_;
};

// A width x height ramp that differs in every frame: pixel (x, y) of frame n
// is x + 3 y + 7 n (mod 256), so a test can tell every byte's origin.
class RampSource : public vp::ImageSource {
 public:
  RampSource(int width, int height, std::optional<uint64_t> frames = std::nullopt)
      : width_(width), height_(height), frames_(frames) {}
  static uint8_t pixel(int x, int y, uint64_t n) {
    return static_cast<uint8_t>(x + 3 * y + 7 * static_cast<int>(n));
  }
  // Its depth (16-bit): even frames only; odd frames have none.
  static uint16_t depth(int x, int y, uint64_t n) {
    return static_cast<uint16_t>(1000 * y + 13 * x + 500 * static_cast<int>(n));
  }
  vp::SourceFrame frame(uint64_t n, double start_s) override {
    vp::SourceFrame f;
    f.grey.create(height_, width_, CV_8UC1);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) f.grey.at<uint8_t>(y, x) = pixel(x, y, n);
    if (n % 2 == 0) {
      f.depth.create(height_, width_, CV_16UC1);
      for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) f.depth.at<uint16_t>(y, x) = depth(x, y, n);
    }
    f.stamp = start_s;
    return f;
  }
  std::optional<uint64_t> count() const override { return frames_; }

 private:
  int width_, height_;
  std::optional<uint64_t> frames_;
};

// A small camera for model tests: width x height active in h_total x v_total
// clocks (25 MHz unless told), frame 0 from `start` (after the registers are
// written at time 0).
inline vp::CameraConfig small_camera(uint64_t width, uint64_t height, uint64_t h_total,
                                     uint64_t v_total, vp::Frequency pclk = vp::Frequency{25000000},
                                     vp::Duration start = vp::Duration::from_us(1)) {
  vp::CameraConfig c;
  c.width = width;
  c.height = height;
  c.h_total = h_total;
  c.v_total = v_total;
  c.pclk_hz = pclk;
  c.start = start;
  return c;
}

// The platform's services, ground truth kept nowhere, and a camera streaming `source`.
struct CameraRig : ServiceSet {
  vp::Tracer& tracer = ServiceSet::tracer;
  vp::StatsRegistry& stats = ServiceSet::stats;
  vp::FrameTable& frames = ServiceSet::frames;
  vp::GroundTruthRecorder truth{{}};
  vp::Camera camera;
  CameraRig(const std::string& name, const vp::CameraConfig& config,
            std::unique_ptr<vp::ImageSource> source)
      : camera(name.c_str(), config, std::move(source), truth, frames, stats, tracer) {}
};

}  // namespace test
