// The HOOFR extractor core against a reference built from OpenCV primitives:
// cv::FAST (TYPE_9_16, no NMS) for the corners, cv::sepFilter2D in doubles
// for the Hessian (exact: every sum is an integer far below 2^53), and
// cv::integral for the retina's box sums. The bucketing, the top-K and the
// pairs are the README's rules, written again here. Equal bit for bit on
// 20 synthetic frames and the shared sample images, at sizes the data sets
// come in; the retina table is what its documented generator gives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ip/hoofr_extract/core.h"
#include "ip/hoofr_extract/retina_pattern.h"
#include "tests/support/image_view.h"
#include "tests/support/shared_data.h"
#include "vp/camera/synthetic_scene.h"

namespace fs = std::filesystem;

namespace {

using test::view;

// The reference: the same rules over OpenCV's primitives.
std::vector<hoofr::Keypoint> reference(const cv::Mat& grey, const hoofr::Config& c) {
  std::vector<cv::KeyPoint> corners;
  cv::FAST(grey, corners, c.threshold, false, cv::FastFeatureDetector::TYPE_9_16);
  std::sort(corners.begin(), corners.end(), [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
    return a.pt.y != b.pt.y ? a.pt.y < b.pt.y : a.pt.x < b.pt.x;
  });
  const int w = grey.cols - 2 * c.border, h = grey.rows - 2 * c.border;
  const cv::Mat smooth = (cv::Mat_<double>(7, 1) << 1, 6, 15, 20, 15, 6, 1);
  const cv::Mat first = (cv::Mat_<double>(7, 1) << -1, -4, -5, 0, 5, 4, 1);
  const cv::Mat second = (cv::Mat_<double>(7, 1) << 1, 2, -1, -4, -1, 2, 1);
  // sepFilter2D correlates (no kernel flip), as the core's sums do.
  cv::Mat dxx, dyy, dxy;
  cv::sepFilter2D(grey, dxx, CV_64F, second, smooth);
  cv::sepFilter2D(grey, dyy, CV_64F, smooth, second);
  cv::sepFilter2D(grey, dxy, CV_64F, first, first);
  cv::Mat sums;
  cv::integral(grey, sums, CV_64F);
  std::vector<std::vector<hoofr::Keypoint>> cells(static_cast<size_t>(c.cells_x * c.cells_y));
  for (const cv::KeyPoint& k : corners) {
    const int x = static_cast<int>(k.pt.x), y = static_cast<int>(k.pt.y);
    if (x < c.border || y < c.border || x >= grey.cols - c.border || y >= grey.rows - c.border)
      continue;
    const int cell = ((y - c.border) * c.cells_y / h) * c.cells_x + (x - c.border) * c.cells_x / w;
    auto& list = cells[static_cast<size_t>(cell)];
    if (static_cast<int>(list.size()) >= c.per_cell) continue;
    const auto at = [&](const cv::Mat& m) { return static_cast<int64_t>(m.at<double>(y, x)); };
    list.push_back({x, y, cell, at(dxx) * at(dyy) - at(dxy) * at(dxy), {}});
  }
  std::vector<hoofr::Keypoint> out;
  for (auto& list : cells) {
    if (static_cast<int>(list.size()) > c.top_k) {
      std::vector<size_t> order(list.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(),
                       [&](size_t a, size_t b) { return list[a].response > list[b].response; });
      order.resize(static_cast<size_t>(c.top_k));
      std::sort(order.begin(), order.end());
      std::vector<hoofr::Keypoint> kept;
      for (size_t i : order) kept.push_back(list[i]);
      list = kept;
    }
    for (hoofr::Keypoint& k : list) {
      double mean[HOOFR_RETINA_POINTS];
      for (int p = 0; p < HOOFR_RETINA_POINTS; ++p) {
        const int px = k.x + hoofr_retina_points[p][0], py = k.y + hoofr_retina_points[p][1];
        const int r = hoofr_retina_points[p][2];
        const double s = sums.at<double>(py + r + 1, px + r + 1) -
                         sums.at<double>(py - r, px + r + 1) - sums.at<double>(py + r + 1, px - r) +
                         sums.at<double>(py - r, px - r);
        mean[p] = s / ((2 * r + 1) * (2 * r + 1));
      }
      for (int b = 0; b < HOOFR_RETINA_PAIRS; ++b) {
        // Means compared as the sums over a common area, exactly.
        const int i = hoofr_retina_pairs[b][0], j = hoofr_retina_pairs[b][1];
        const double ai = (2 * hoofr_retina_points[i][2] + 1) * (2 * hoofr_retina_points[i][2] + 1);
        const double aj = (2 * hoofr_retina_points[j][2] + 1) * (2 * hoofr_retina_points[j][2] + 1);
        if (std::llround(mean[i] * ai) * static_cast<int64_t>(aj) >=
            std::llround(mean[j] * aj) * static_cast<int64_t>(ai))
          k.descriptor[static_cast<size_t>(b / 8)] |= static_cast<uint8_t>(1u << (b % 8));
      }
      out.push_back(k);
    }
  }
  return out;
}

void expect_equal_to_reference(const cv::Mat& grey, const std::string& what,
                               const hoofr::Config& config = {}) {
  const std::vector<hoofr::Keypoint> want = reference(grey, config);
  std::vector<uint32_t> start;
  const std::vector<hoofr::Keypoint> got = hoofr::extract(view(grey), config, &start);
  ASSERT_EQ(got.size(), want.size()) << what;
  for (size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], want[i]) << what << " #" << i;
  // The per-cell index covers the list in cell order.
  ASSERT_EQ(start.size(), static_cast<size_t>(config.cells_x * config.cells_y + 1));
  EXPECT_EQ(start.back(), got.size());
  for (size_t c = 0; c + 1 < start.size(); ++c)
    for (uint32_t k = start[c]; k < start[c + 1]; ++k) ASSERT_EQ(got[k].cell, static_cast<int>(c));
}

cv::Mat synthetic_frame(int n, int width, int height) {
  const vp::SyntheticScene scene("room_box", 3);
  const auto k = vp::PinholeIntrinsics::from_fov(width, height, 60);
  const vp::Pose pose = vp::Trajectory(n % 2 ? "shake" : "circle", 0.5, 3).at(0.1 * n);
  cv::Mat grey, depth;
  scene.render(pose, k, grey, depth);
  return grey;
}

}  // namespace

TEST(HoofrExtractCore, EqualsTheOpenCvBuiltReferenceOnSyntheticFrames) {
  size_t keypoints = 0;
  for (int n = 0; n < 20; ++n) {
    const cv::Mat grey = synthetic_frame(n, 640, 480);
    expect_equal_to_reference(grey, "synthetic frame " + std::to_string(n));
    keypoints += hoofr::extract(view(grey), {}).size();
  }
  EXPECT_GT(keypoints, 20u * 300u);  // a textured room: hundreds per frame
}

TEST(HoofrExtractCore, EqualsTheReferenceAtDataSetSizesAndWithAFullerTopK) {
  // 752x480 (EuRoC), 1241x376 (KITTI, an odd width), 1280x720; and a
  // configuration whose top-K drops candidates (20 per cell, keep 5).
  for (const auto& [w, h] : {std::pair{752, 480}, {1241, 376}, {1280, 720}})
    expect_equal_to_reference(synthetic_frame(3, w, h),
                              std::to_string(w) + "x" + std::to_string(h));
  hoofr::Config fuller;
  fuller.per_cell = 20;
  fuller.top_k = 5;
  fuller.threshold = 5;
  expect_equal_to_reference(synthetic_frame(4, 640, 480), "per_cell 20, top_k 5", fuller);
}

TEST(HoofrExtractCore, EqualsTheReferenceOnTheSampleImages) {
  SLAMVP_NEEDS_DIRECTORY(test::shared_images());
  size_t images = 0;
  for (const auto& e : fs::directory_iterator(test::shared_images())) {
    const cv::Mat grey = cv::imread(e.path().string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty() || !hoofr::grid_problem(grey.cols, grey.rows, {}).empty()) continue;
    expect_equal_to_reference(grey, e.path().filename().string());
    ++images;
  }
  EXPECT_GT(images, 0u);
}

TEST(HoofrExtractCore, CellsKeepTheirFirstCornersAndBucketTheRegionByTheRule) {
  const hoofr::Grid g = hoofr::grid_of(640, 480, {});
  // 578 x 418 pixels inside the border: cell columns of 24 or 25 pixels.
  EXPECT_EQ(g.cell_of(30, 100), -1);
  EXPECT_EQ(g.cell_of(31, 31), 0);
  EXPECT_EQ(g.cell_of(31 + 24, 31), 0);  // 24 * 24 / 578 = 0
  EXPECT_EQ(g.cell_of(31 + 25, 31), 1);  // 25 * 24 / 578 = 1
  EXPECT_EQ(g.cell_of(608, 448), 14 * 24 - 1);
  EXPECT_EQ(g.cell_of(609, 448), -1);
  // No cell keeps more than per_cell; the per-frame bound is cells x 10.
  const cv::Mat grey = synthetic_frame(0, 640, 480);
  std::vector<uint32_t> start;
  const auto keypoints = hoofr::extract(view(grey), {}, &start);
  EXPECT_LE(keypoints.size(), 336u * 10u);
  for (size_t c = 0; c + 1 < start.size(); ++c) EXPECT_LE(start[c + 1] - start[c], 10u);
  EXPECT_NE(hoofr::grid_problem(85, 200, {}), "");
  EXPECT_EQ(hoofr::grid_problem(86, 76, {}), "");
}

TEST(HoofrExtractCore, CellRowBoundsIntegralRowsAndReachAreWhatAStreamNeeds) {
  // Each cell row's rows are exactly those the cell rule puts in it, at
  // every data-set size; the integral filled a few rows at a time equals the
  // whole one; no retina box reaches past kDescriptorReach (and one reaches it).
  for (const auto& [w, h] : {std::pair{640, 480}, {752, 480}, {1241, 376}, {1280, 720}, {86, 76}}) {
    const hoofr::Grid g = hoofr::grid_of(w, h, {});
    EXPECT_EQ(g.row_begin(0), 31);
    EXPECT_EQ(g.row_end(g.cells_y - 1), h - 31);
    for (int cy = 0; cy < g.cells_y; ++cy) {
      EXPECT_LT(g.row_begin(cy), g.row_end(cy));
      for (int y = g.row_begin(cy); y < g.row_end(cy); ++y)
        EXPECT_EQ(g.cell_of(31, y) / g.cells_x, cy) << w << "x" << h << " row " << y;
    }
  }
  const cv::Mat grey = synthetic_frame(3, 640, 480);
  const hoofr::Integral whole(view(grey));
  hoofr::Integral streamed(640, 480);
  for (int rows = 7; rows < 480 + 7; rows += 7) streamed.fill_rows(view(grey), rows);
  EXPECT_EQ(streamed.rows_filled, 480);
  EXPECT_EQ(streamed.sums, whole.sums);
  int reach = 0;
  for (const auto& p : hoofr_retina_points)
    reach = std::max({reach, std::abs(p[0]) + p[2], std::abs(p[1]) + p[2]});
  EXPECT_EQ(reach, hoofr::kDescriptorReach);
}

TEST(HoofrExtractCore, TheHessianNeedsSixtyFourBits) {
  // A bright pixel on black: Dxx = Dyy = 255 * (-4) * 20 = -20400 at the
  // centre and Dxy = 0 (the kernels of README.md "Hessian"). A dark 3x3 blob
  // on white: the kernels sum to 0, so Dxx = Dyy = -255 * (-1 - 4 - 1) *
  // (15 + 20 + 15) = 76500, Dxy = 0, and the response 76500^2 is past 2^31,
  // where the original's 32-bit arithmetic wrapped.
  cv::Mat dot(15, 15, CV_8UC1, cv::Scalar(0));
  dot.at<uint8_t>(7, 7) = 255;
  EXPECT_EQ(hoofr::hessian_response(view(dot), 7, 7), int64_t{20400} * 20400);
  cv::Mat blob(15, 15, CV_8UC1, cv::Scalar(255));
  blob(cv::Rect(6, 6, 3, 3)).setTo(0);
  EXPECT_EQ(hoofr::hessian_response(view(blob), 7, 7), int64_t{76500} * 76500);
  EXPECT_GT(int64_t{76500} * 76500, int64_t{1} << 31);
}

TEST(HoofrExtractCore, TheRetinaTableIsItsGeneratorsRule) {
  // make_retina_pattern.py's rule, computed again: rings of radius 20,
  // 14.17, 9.5, 6, 3.67, 2.5 (odd rings turned by pi/8), offsets and box
  // half-sizes (radius / 2) rounded half away from zero; the centre with
  // ring 5's box; pair k the (k * 1176 / 256)-th of the pairs i < j.
  const double radii[6] = {20.0, 14.17, 9.5, 6.0, 3.67, 2.5};
  auto round_away = [](double v) {
    return static_cast<int>(v < 0 ? -std::floor(-v + 0.5) : std::floor(v + 0.5));
  };
  for (int ring = 0; ring < 6; ++ring) {
    for (int k = 0; k < 8; ++k) {
      const double angle = k * M_PI / 4 + (ring % 2 ? M_PI / 8 : 0.0);
      const int p = ring * 8 + k;
      EXPECT_EQ(hoofr_retina_points[p][0], round_away(radii[ring] * std::cos(angle))) << p;
      EXPECT_EQ(hoofr_retina_points[p][1], round_away(radii[ring] * std::sin(angle))) << p;
      EXPECT_EQ(hoofr_retina_points[p][2], round_away(radii[ring] / 2)) << p;
    }
  }
  EXPECT_EQ(hoofr_retina_points[48][0], 0);
  EXPECT_EQ(hoofr_retina_points[48][2], 1);
  std::vector<std::pair<int, int>> every;
  for (int i = 0; i < 49; ++i)
    for (int j = i + 1; j < 49; ++j) every.emplace_back(i, j);
  ASSERT_EQ(every.size(), 1176u);
  for (int k = 0; k < 256; ++k) {
    const auto [i, j] = every[static_cast<size_t>(k) * 1176 / 256];
    EXPECT_EQ(hoofr_retina_pairs[k][0], i) << k;
    EXPECT_EQ(hoofr_retina_pairs[k][1], j) << k;
  }
}
