// The firmware's HOOFR twins (sw/vision/hoofr_{extract,match}_sw.c, plain
// C, built here for the host as they are for the ARM) against the IP cores:
// records equal to hoofr::extract keypoint for keypoint (position, cell,
// response, descriptor) on synthetic frames at the data sets' sizes and with
// a top-K that drops candidates; results equal to hoofr::match on random
// tables; the cell index from the records. The ISS runs the same source
// (tests/integration: HW and SW dumps byte-identical).
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

extern "C" {
#include "hoofr_extract_sw.h"
#include "hoofr_match_sw.h"
}
#include "ip/hoofr_extract/core.h"
#include "ip/hoofr_match/core.h"
#include "tests/support/image_view.h"
#include "vp/camera/synthetic_scene.h"

namespace {

hoofr_extract_config sw_config(const hoofr::Config& c, unsigned max_keypoints = 3360) {
  return {static_cast<unsigned>(c.threshold),
          static_cast<unsigned>(c.cells_x),
          static_cast<unsigned>(c.cells_y),
          static_cast<unsigned>(c.border),
          static_cast<unsigned>(c.per_cell),
          static_cast<unsigned>(c.top_k),
          max_keypoints};
}

std::vector<hoofr_record> run_sw(const cv::Mat& grey, const hoofr_extract_config& c,
                                 hoofr_extract_result* result) {
  std::vector<uint64_t> scratch(
      (hoofr_extract_sw_scratch_bytes(static_cast<unsigned>(grey.cols),
                                      static_cast<unsigned>(grey.rows), &c) +
       7) /
      8);
  std::vector<hoofr_record> out(c.max_keypoints);
  *result = hoofr_extract_sw(grey.data, static_cast<unsigned>(grey.cols),
                             static_cast<unsigned>(grey.rows), static_cast<unsigned>(grey.step), &c,
                             scratch.data(), out.data());
  out.resize(result->keypoints);
  return out;
}

cv::Mat frame(int n, int width, int height) {
  const vp::SyntheticScene scene("room_box", 3);
  cv::Mat grey, depth;
  scene.render(vp::Trajectory(n % 2 ? "shake" : "circle", 0.5, 3).at(0.1 * n),
               vp::PinholeIntrinsics::from_fov(width, height, 60), grey, depth);
  return grey;
}

}  // namespace

TEST(HoofrSw, ExtractionEqualsTheCoreAtDataSetSizesAndTopKs) {
  size_t compared = 0;
  for (const auto& [w, h] : {std::pair{640, 480}, {752, 480}, {1241, 376}, {1280, 720}}) {
    for (int n = 0; n < 3; ++n) {
      hoofr::Config c;
      c.top_k = n == 2 ? 3 : 10;
      c.threshold = n == 1 ? 20 : 7;
      const cv::Mat grey = frame(n, w, h);
      hoofr_extract_result r{};
      const auto got = run_sw(grey, sw_config(c), &r);
      const auto want = hoofr::extract(test::view(grey), c);
      ASSERT_EQ(got.size(), want.size()) << w << "x" << h << " frame " << n;
      for (size_t i = 0; i < want.size(); ++i) {
        ASSERT_EQ(got[i].x, want[i].x) << i;
        ASSERT_EQ(got[i].y, want[i].y) << i;
        ASSERT_EQ(got[i].cell, want[i].cell) << i;
        ASSERT_EQ(got[i].kind, HOOFR_KIND_KEYPOINT);
        ASSERT_EQ(got[i].u.keypoint.response, want[i].response) << i;
        ASSERT_EQ(std::memcmp(got[i].u.keypoint.descriptor, want[i].descriptor.data(), 32), 0) << i;
      }
      compared += want.size();
      // The counts the IP's end record carries, against the core's per row.
      const hoofr::Grid g = hoofr::grid_of(w, h, c);
      const hoofr::Integral integral(test::view(grey));
      hoofr::CellRowCounts total{}, row{};
      std::vector<hoofr::Keypoint> ignored;
      for (int cy = 0; cy < g.cells_y; ++cy) {
        hoofr::extract_cell_row(test::view(grey), integral, g, c, cy, ignored, &row);
        total.corners += row.corners;
        total.full_cells += row.full_cells;
      }
      EXPECT_EQ(r.corners, total.corners);
      EXPECT_EQ(r.full_cells, total.full_cells);
      EXPECT_EQ(r.dropped, 0u);
    }
  }
  EXPECT_GT(compared, 3000u);
}

TEST(HoofrSw, EqualResponsesKeepTheEarlierCornersInTheTopK) {
  // Ten identical dots in cell (0, 0) of a VGA frame: equal Hessian
  // responses, so a top-K of 3 keeps the first three in raster order, as
  // the core does.
  cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(50));
  for (int i = 0; i < 10; ++i) grey.at<uint8_t>(33 + 5 * (i / 5), 32 + 4 * (i % 5)) = 200;
  hoofr::Config c;
  c.top_k = 3;
  hoofr_extract_result r{};
  const auto got = run_sw(grey, sw_config(c), &r);
  const auto want = hoofr::extract(test::view(grey), c);
  ASSERT_EQ(want.size(), 3u);
  ASSERT_EQ(want[0].response, want[2].response);
  ASSERT_EQ(got.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(got[i].x, want[i].x) << i;
    EXPECT_EQ(got[i].y, want[i].y) << i;
  }
  EXPECT_EQ(got[0].x, 32);
  EXPECT_EQ(got[2].x, 40);
}

TEST(HoofrSw, MaxKeypointsKeepsTheFirstRecords) {
  const cv::Mat grey = frame(0, 640, 480);
  hoofr_extract_result all{}, some{};
  const auto everything = run_sw(grey, sw_config({}), &all);
  const auto first = run_sw(grey, sw_config({}, 100), &some);
  ASSERT_GT(all.keypoints, 100u);
  EXPECT_EQ(some.keypoints, 100u);
  EXPECT_EQ(some.dropped, all.keypoints - 100);
  EXPECT_EQ(std::memcmp(first.data(), everything.data(), 100 * sizeof(hoofr_record)), 0);
}

TEST(HoofrSw, MatchingEqualsTheCoreAndTheIndexIsTheCores) {
  std::mt19937 random(17);
  for (int round = 0; round < 4; ++round) {
    // Records in cell order, cells empty, full or in between; some repeats.
    hoofr::MatchTable tables[2];
    std::vector<hoofr_record> records[2];
    for (int t = 0; t < 2; ++t) {
      tables[t].cell_start.push_back(0);
      for (uint16_t c = 0; c < 24 * 14; ++c) {
        const auto kind = random() % 4;
        const auto n = kind == 0 ? 0 : kind == 1 ? 10 : random() % 11;
        for (unsigned k = 0; k < n; ++k) {
          hoofr::MatchDescriptor d;
          for (auto& b : d) b = static_cast<uint8_t>(random());
          if (!tables[t].descriptors.empty() && random() % 8 == 0) d = tables[t].descriptors.back();
          tables[t].descriptors.push_back(d);
          tables[t].cells.push_back(c);
          hoofr_record r{};
          r.cell = c;
          r.kind = HOOFR_KIND_KEYPOINT;
          std::memcpy(r.u.keypoint.descriptor, d.data(), 32);
          records[t].push_back(r);
        }
        tables[t].cell_start.push_back(static_cast<uint32_t>(tables[t].descriptors.size()));
      }
    }
    std::vector<uint16_t> index[2];
    for (int t = 0; t < 2; ++t) {
      index[t].resize(24 * 14 + 1);
      ASSERT_EQ(hoofr_cell_index(records[t].data(), static_cast<unsigned>(records[t].size()),
                                 24 * 14, index[t].data()),
                0);
      for (size_t c = 0; c < index[t].size(); ++c)
        ASSERT_EQ(index[t][c], tables[t].cell_start[c]) << c;
    }
    std::vector<hoofr_match_result> got(records[0].size());
    const uint32_t comparisons = hoofr_match_sw(
        records[0].data(), index[0].data(), records[1].data(), index[1].data(), 24, 14, got.data());
    const auto want = hoofr::match(tables[0], tables[1]);
    uint64_t counted = 0;
    for (size_t q = 0; q < want.size(); ++q) {
      ASSERT_EQ(got[q].best_index, want[q].best_index) << q;
      ASSERT_EQ(got[q].best_distance, want[q].best_distance) << q;
      ASSERT_EQ(got[q].second_distance, want[q].second_distance) << q;
      ASSERT_EQ(got[q].candidates, want[q].candidates) << q;
      counted += want[q].candidates;
    }
    EXPECT_EQ(comparisons, counted);
  }
}

TEST(HoofrSw, TheIndexRefusesRecordsOutOfCellOrder) {
  hoofr_record r[3]{};
  r[0].cell = 2;
  r[1].cell = 1;
  uint16_t index[5];
  EXPECT_EQ(hoofr_cell_index(r, 2, 4, index), -1);
  r[1].cell = 4;  // past the last cell
  EXPECT_EQ(hoofr_cell_index(r, 2, 4, index), -1);
  r[1].cell = 3;
  ASSERT_EQ(hoofr_cell_index(r, 2, 4, index), 0);
  const uint16_t want[5] = {0, 0, 0, 1, 2};
  EXPECT_EQ(std::memcmp(index, want, sizeof want), 0);
}
