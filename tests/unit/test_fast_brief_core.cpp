// The FAST + BRIEF core: its keypoints equal cv::FAST(TYPE_9_16) exactly, on
// the shared sample images and on synthetic frames, at thresholds 10, 20, 40
// with and without NMS (OpenCV reports a response only with NMS: scores are
// compared there), and the BRIEF pattern table is what its documented
// generator gives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <tuple>

#include "ip/fast_brief/brief_pattern.h"
#include "ip/fast_brief/core.h"
#include "ip/fast_brief/line_buffers.h"
#include "ip/fast_brief/stream_extractor.h"
#include "tests/support/brief_reference.h"
#include "tests/support/image_view.h"
#include "tests/support/shared_data.h"
#include "vp/camera/synthetic_scene.h"

namespace fs = std::filesystem;

namespace {

using test::view;

fs::path sample_images() {
  return test::shared_images();
}

// Calls check(grey, name) for each readable image of ../shared/data/images;
// returns how many.
template <typename Check>
size_t for_each_sample_image(Check check) {
  size_t count = 0;
  for (const auto& e : fs::directory_iterator(sample_images())) {
    const cv::Mat grey = cv::imread(e.path().string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty()) continue;
    check(grey, e.path().filename().string());
    ++count;
  }
  return count;
}

// The 20 synthetic VGA frames the tests use (circle and shake, alternately).
template <typename Check>
void for_each_synthetic_frame(Check check) {
  const vp::SyntheticScene scene("room_box", 3);
  const auto k = vp::PinholeIntrinsics::from_fov(640, 480, 60);
  for (int n = 0; n < 20; ++n) {
    const vp::Pose pose = vp::Trajectory(n % 2 ? "shake" : "circle", 0.5, 3).at(0.1 * n);
    cv::Mat grey, depth;
    scene.render(pose, k, grey, depth);
    check(grey, "synthetic frame " + std::to_string(n));
  }
}

void expect_same_as_opencv(const cv::Mat& grey, const std::string& what) {
  for (int t : {10, 20, 40}) {
    for (bool nms : {false, true}) {
      std::vector<cv::KeyPoint> kp;
      cv::FAST(grey, kp, t, nms, cv::FastFeatureDetector::TYPE_9_16);
      const auto ours = fast_brief::detect(view(grey), t, nms);
      ASSERT_EQ(ours.size(), kp.size()) << what << " t=" << t << " nms=" << nms;
      for (size_t i = 0; i < kp.size(); ++i) {
        ASSERT_EQ(ours[i].x, static_cast<int>(kp[i].pt.x)) << what << " #" << i;
        ASSERT_EQ(ours[i].y, static_cast<int>(kp[i].pt.y)) << what << " #" << i;
        if (nms) {
          ASSERT_EQ(ours[i].score, static_cast<int>(kp[i].response)) << what << " #" << i;
        }
        ASSERT_GE(ours[i].score, t);
      }
    }
  }
}

}  // namespace

TEST(FastBriefCore, KeypointsEqualOpenCvOnTheSampleImages) {
  SLAMVP_NEEDS_DIRECTORY(sample_images());
  EXPECT_GT(for_each_sample_image(expect_same_as_opencv), 0u);
}

TEST(FastBriefCore, KeypointsEqualOpenCvOnSyntheticFrames) {
  for_each_synthetic_frame(expect_same_as_opencv);
}

TEST(FastBriefCore, ScoreIsTheLargestThresholdThatKeepsTheCorner) {
  // A bright pixel on a dark ground: every circle pixel is 100 darker.
  cv::Mat m(9, 9, CV_8UC1, cv::Scalar(50));
  m.at<uint8_t>(4, 4) = 150;
  EXPECT_EQ(fast_brief::fast_score(view(m), 4, 4), 99);
  EXPECT_EQ(fast_brief::detect(view(m), 99, false).size(), 1u);
  EXPECT_EQ(fast_brief::detect(view(m), 100, false).size(), 0u);
  // Eight darker circle pixels in a row are not enough.
  for (int k = 8; k < 16; ++k)
    m.at<uint8_t>(4 + fast_brief::kCircle[k][1], 4 + fast_brief::kCircle[k][0]) = 150;
  EXPECT_LT(fast_brief::fast_score(view(m), 4, 4), 0);
}

TEST(FastBriefCore, BriefPatternIsWhatItsGeneratorGives) {
  const std::vector<test::BriefPair> table = test::regenerate_brief_pattern(BRIEF_PATTERN_SEED);
  ASSERT_EQ(table.size(), static_cast<size_t>(BRIEF_PAIRS));
  for (int m = 0; m < BRIEF_PAIRS; ++m) {
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(brief_pattern[m][k], table[static_cast<size_t>(m)][static_cast<size_t>(k)]) << m;
  }
}

TEST(FastBriefCore, DescriptorsEqualAReferenceWrittenFromTheDefinition) {
  // Every corner of the 20 synthetic frames (and of the sample images when
  // present), those 3 pixels from the border included: the core's
  // descriptor equals the test's own BRIEF over the regenerated table.
  const std::vector<test::BriefPair> pattern = test::regenerate_brief_pattern();
  size_t checked = 0;
  auto check = [&](const cv::Mat& grey, const std::string& what) {
    for (const fast_brief::Corner& c : fast_brief::detect(view(grey), 20, true)) {
      const fast_brief::Descriptor d = fast_brief::brief(view(grey), c.x, c.y);
      std::string hex;
      for (uint8_t b : d) {
        hex += "0123456789abcdef"[b >> 4];
        hex += "0123456789abcdef"[b & 15];
      }
      ASSERT_EQ(hex, test::reference_brief_hex(grey, c.x, c.y, pattern))
          << what << " (" << c.x << ", " << c.y << ")";
      ++checked;
    }
  };
  for_each_synthetic_frame(check);
  EXPECT_GT(checked, 200u);
  if (fs::is_directory(sample_images())) for_each_sample_image(check);
}

TEST(FastBriefLineBuffers, ARunOfDescriptorsEqualsTheCoresPixelByPixel) {
  // Every pixel of every line, runs of every alignment against the 32-pixel
  // blocks and the 4-pixel border (the edge pixels repeated), on random
  // frames of widths that are no multiple of anything, including one
  // narrower than a block.
  for (const int width : {9, 37, 75, 752}) {
    const int height = 13;
    cv::Mat grey(height, width, CV_8UC1);
    cv::randu(grey, 0, 256);
    fast_brief::LineBuffers lines(width, height);
    size_t checked = 0;
    for (int y = 0; y < height + 4; ++y) {
      if (y < height) lines.store(y, 0, grey.ptr<uint8_t>(y), width);
      const int row = y - 4;  // its 9 lines are in
      if (row < 0) continue;
      for (const int step : {1, 5, 33, width}) {
        for (int x0 = 0; x0 < width; x0 += step) {
          const int count = std::min(step, width - x0);
          std::vector<fast_brief::Descriptor> run(static_cast<size_t>(count));
          lines.describe_run(x0, count, row, run.data());
          for (int i = 0; i < count; ++i) {
            ASSERT_EQ(run[static_cast<size_t>(i)], fast_brief::brief(view(grey), x0 + i, row))
                << "width " << width << " (" << x0 + i << ", " << row << ") run " << x0 << "+"
                << count;
            ++checked;
          }
        }
      }
    }
    EXPECT_EQ(checked, 4u * static_cast<size_t>(width * height));
  }
}

TEST(FastBriefCore, BriefBitsFollowThePairsAndThePackingRule) {
  cv::Mat m(9, 9, CV_8UC1);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x)
      m.at<uint8_t>(y, x) = static_cast<uint8_t>(x * 9 + y);  // grows with x, then y
  const fast_brief::Descriptor d = fast_brief::brief(view(m), 4, 4);
  for (int i = 0; i < BRIEF_PAIRS; ++i) {
    const signed char* p = brief_pattern[i];
    const bool expected = (p[0] * 9 + p[1]) < (p[2] * 9 + p[3]);
    EXPECT_EQ((d[static_cast<size_t>(i / 8)] >> (i % 8)) & 1, expected ? 1 : 0) << i;
  }
}

// --- the stream extractor (the IP's datapath) -------------------------------------------

namespace {

// Pushes `grey` through the extractor in chunks of `chunk` pixels (0: whole
// lines) and returns the features in the order they were decided.
std::vector<fast_brief::Feature> stream(const cv::Mat& grey, int t, bool nms, int chunk) {
  fast_brief::StreamExtractor ex(grey.cols, grey.rows);
  ex.start_frame(t, nms);
  std::vector<fast_brief::Feature> out;
  for (int y = 0; y < grey.rows; ++y) {
    const int step = chunk ? chunk : grey.cols;
    for (int x = 0; x < grey.cols; x += step)
      ex.push(y, x, grey.ptr<uint8_t>(y) + x, std::min(step, grey.cols - x), out);
  }
  EXPECT_TRUE(ex.frame_done());
  return out;
}

void expect_stream_same_as_opencv(const cv::Mat& grey, const std::string& what) {
  for (int t : {10, 20, 40}) {
    for (bool nms : {false, true}) {
      std::vector<cv::KeyPoint> kp;
      cv::FAST(grey, kp, t, nms, cv::FastFeatureDetector::TYPE_9_16);
      const auto reference = fast_brief::detect(view(grey), t, nms);
      for (int chunk : {0, 7}) {
        const auto ours = stream(grey, t, nms, chunk);
        ASSERT_EQ(ours.size(), kp.size()) << what << " t=" << t << " nms=" << nms;
        for (size_t i = 0; i < kp.size(); ++i) {
          ASSERT_EQ(ours[i].x, static_cast<int>(kp[i].pt.x)) << what << " #" << i;
          ASSERT_EQ(ours[i].y, static_cast<int>(kp[i].pt.y)) << what << " #" << i;
          if (nms) {
            ASSERT_EQ(ours[i].score, static_cast<int>(kp[i].response)) << what;
          }
          ASSERT_EQ(ours[i].score, reference[i].score) << what << " #" << i;
          ASSERT_EQ(ours[i].descriptor, fast_brief::brief(view(grey), ours[i].x, ours[i].y))
              << what << " #" << i;
        }
      }
    }
  }
}

}  // namespace

TEST(FastBriefStream, EqualsOpenCvAndTheCoreOnTheSampleImages) {
  SLAMVP_NEEDS_DIRECTORY(sample_images());
  EXPECT_GT(for_each_sample_image(expect_stream_same_as_opencv), 0u);
}

TEST(FastBriefStream, EqualsOpenCvAndTheCoreOnSyntheticFrames) {
  for_each_synthetic_frame(expect_stream_same_as_opencv);
}

TEST(FastBriefStream, DecidesEachCentreWhenItsWindowIsIn) {
  // One corner at (10, 10) of a 32 x 24 image: decided by the pixel (14, 14),
  // not before; a corner in the last candidate column and row only once its
  // line, and the frame, have ended.
  cv::Mat m(24, 32, CV_8UC1, cv::Scalar(50));
  m.at<uint8_t>(10, 10) = 200;
  m.at<uint8_t>(20, 28) = 200;  // (28, 20): the last candidate column and row
  fast_brief::StreamExtractor ex(32, 24);
  ex.start_frame(20, true);
  std::vector<fast_brief::Feature> out;
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 32; ++x) {
      ex.push(y, x, &m.at<uint8_t>(y, x), 1, out);
      const bool first_in = y > 14 || (y == 14 && x >= 14);
      const bool frame_over = y == 23 && x == 31;  // (32, 24) is in the blanking after it
      ASSERT_EQ(out.size(), (first_in ? 1u : 0u) + (frame_over ? 1u : 0u)) << x << "," << y;
    }
  }
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].x, 28);
  EXPECT_EQ(out[1].y, 20);
  EXPECT_TRUE(ex.frame_done());
}
