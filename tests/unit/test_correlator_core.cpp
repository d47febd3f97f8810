// The correlator core against brute force: every pixel of every window, its
// BRIEF descriptor from the FAST + BRIEF core, the Hamming distance as
// OpenCV computes it (cv::norm, NORM_HAMMING), the first smallest in raster order; on random
// windows, some cut by the image border, some empty or disabled.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <random>

#include "ip/correlator/core.h"
#include "ip/correlator/stream_correlator.h"
#include "tests/support/image_view.h"
#include "vp/camera/synthetic_scene.h"

namespace {

using test::view;

// OpenCV's Hamming distance (what cv::BFMatcher with NORM_HAMMING uses).
int opencv_hamming(const fast_brief::Descriptor& a, const fast_brief::Descriptor& b) {
  const cv::Mat ma(1, 16, CV_8UC1, const_cast<uint8_t*>(a.data()));
  const cv::Mat mb(1, 16, CV_8UC1, const_cast<uint8_t*>(b.data()));
  return static_cast<int>(cv::norm(ma, mb, cv::NORM_HAMMING));
}

correlator::Result brute_force(const cv::Mat& image, const correlator::Slot& s) {
  correlator::Result best;
  if (!s.enabled) return best;
  for (int y = s.window.y0; y <= s.window.y1; ++y)
    for (int x = s.window.x0; x <= s.window.x1; ++x) {
      if (x < 0 || y < 0 || x >= image.cols || y >= image.rows) continue;
      const int d = opencv_hamming(s.descriptor, fast_brief::brief(view(image), x, y));
      if (!best.valid || d < best.distance) best = {true, d, x, y};
    }
  return best;
}

}  // namespace

TEST(CorrelatorCore, EqualsBruteForceOnRandomWindows) {
  cv::Mat grey, depth;
  vp::SyntheticScene("room_box", 5)
      .render(vp::Trajectory("circle", 0.5, 5).at(0.2),
              vp::PinholeIntrinsics::from_fov(320, 240, 60), grey, depth);
  std::mt19937 rng(7);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int round = 0; round < 20; ++round) {
    std::vector<correlator::Slot> slots(20);
    for (size_t i = 0; i < slots.size(); ++i) {
      correlator::Slot& s = slots[i];
      const int cx = uniform(-10, grey.cols + 10), cy = uniform(-10, grey.rows + 10);
      const int hw = uniform(0, 24), hh = uniform(0, 24);
      s.window = {cx - hw, cy - hh, cx + hw, cy + hh};
      if (i % 7 == 3) s.window = {cx, cy, cx - 1, cy};  // empty
      s.enabled = i % 9 != 4;
      // Half the descriptors are a pixel's own (a distance 0 exists), half random.
      if (i % 2) {
        s.descriptor =
            fast_brief::brief(view(grey), uniform(0, grey.cols - 1), uniform(0, grey.rows - 1));
      } else {
        for (auto& b : s.descriptor) b = static_cast<uint8_t>(uniform(0, 255));
      }
    }
    const auto results = correlator::correlate(view(grey), slots);
    ASSERT_EQ(results.size(), slots.size());
    for (size_t i = 0; i < slots.size(); ++i)
      ASSERT_EQ(results[i], brute_force(grey, slots[i]))
          << "round " << round << " slot " << i << ": " << results[i].distance << " at "
          << results[i].x << "," << results[i].y;
  }
}

TEST(CorrelatorCore, HammingEqualsOpenCvsNormHamming) {
  std::mt19937 rng(11);
  for (int i = 0; i < 10000; ++i) {
    fast_brief::Descriptor a, b;
    for (auto& x : a) x = static_cast<uint8_t>(rng());
    for (auto& x : b) x = static_cast<uint8_t>(rng());
    if (i % 3 == 0) {  // a close pair: one bit apart
      b = a;
      b[static_cast<size_t>(i % 16)] ^= static_cast<uint8_t>(1u << (i % 8));
    }
    ASSERT_EQ(correlator::hamming(a, b), opencv_hamming(a, b)) << i;
  }
}

TEST(CorrelatorCore, TiesGoToTheFirstPixelInRasterOrder) {
  // A flat image: every pixel has the same descriptor, so every distance ties.
  const cv::Mat flat(40, 40, CV_8UC1, cv::Scalar(90));
  correlator::Slot s;
  s.enabled = true;
  s.window = {5, 7, 30, 20};
  const auto r = correlator::correlate(view(flat), {s});
  ASSERT_TRUE(r[0].valid);
  EXPECT_EQ(r[0].x, 5);
  EXPECT_EQ(r[0].y, 7);
  EXPECT_EQ(r[0].distance, correlator::hamming(s.descriptor, fast_brief::brief(view(flat), 5, 7)));
}

TEST(CorrelatorStream, EqualsTheCoreInLineAndPixelChunks) {
  cv::Mat grey, depth;
  vp::SyntheticScene("room", 2).render(vp::Trajectory("shake", 0.5, 2).at(0.4),
                                       vp::PinholeIntrinsics::from_fov(160, 120, 60), grey, depth);
  std::vector<correlator::Slot> slots(6);
  const int boxes[6][4] = {{-5, -5, 10, 8},    {150, 110, 170, 130}, {40, 30, 70, 50},
                           {0, 100, 159, 119}, {80, 0, 80, 0},       {100, 60, 90, 70}};
  for (size_t i = 0; i < slots.size(); ++i) {
    slots[i].enabled = true;
    slots[i].window = {boxes[i][0], boxes[i][1], boxes[i][2], boxes[i][3]};
    slots[i].descriptor = fast_brief::brief(view(grey), 50 + 10 * static_cast<int>(i), 40);
  }
  const auto expected = correlator::correlate(view(grey), slots);
  for (int chunk : {0, 1, 13}) {
    correlator::StreamCorrelator s(grey.cols, grey.rows);
    s.start_frame(slots);
    for (int y = 0; y < grey.rows; ++y) {
      const int step = chunk ? chunk : grey.cols;
      for (int x = 0; x < grey.cols; x += step)
        s.push(y, x, grey.ptr<uint8_t>(y) + x, std::min(step, grey.cols - x));
    }
    EXPECT_TRUE(s.frame_done());
    for (size_t i = 0; i < slots.size(); ++i)
      EXPECT_EQ(s.results()[i], expected[i]) << chunk << " " << i;
  }
}
