// The HOOFR matcher core against a brute force: for every query, every
// current keypoint whose cell is within one cell column and row, distances
// by cv::norm(NORM_HAMMING), sorted by (distance, index): the best is the
// first, the second best the next one's distance. On random tables with
// empty cells, full cells (10) and planted ties.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <random>

#include "ip/hoofr_match/core.h"

namespace {

using hoofr::MatchDescriptor;
using hoofr::MatchTable;

// Random keypoints in cell order: each cell empty, full (10) or in between.
MatchTable random_table(std::mt19937& random, int cells_x, int cells_y) {
  MatchTable t;
  t.cells_x = cells_x;
  t.cells_y = cells_y;
  t.cell_start.push_back(0);
  for (int c = 0; c < cells_x * cells_y; ++c) {
    const auto kind = random() % 4;
    const auto n = kind == 0 ? 0 : kind == 1 ? 10 : random() % 11;
    for (unsigned k = 0; k < n; ++k) {
      MatchDescriptor d;
      for (auto& b : d) b = static_cast<uint8_t>(random());
      // One in eight repeats the keypoint before it: equal distances.
      if (!t.descriptors.empty() && random() % 8 == 0) d = t.descriptors.back();
      t.descriptors.push_back(d);
      t.cells.push_back(static_cast<uint16_t>(c));
    }
    t.cell_start.push_back(static_cast<uint32_t>(t.descriptors.size()));
  }
  return t;
}

hoofr::MatchResult brute_force(const MatchDescriptor& query, int cell, const MatchTable& current) {
  const int qx = cell % current.cells_x, qy = cell / current.cells_x;
  std::vector<std::pair<int, int>> found;  // (distance, index)
  const cv::Mat q(1, 32, CV_8UC1, const_cast<uint8_t*>(query.data()));
  for (size_t k = 0; k < current.descriptors.size(); ++k) {
    const int cx = current.cells[k] % current.cells_x, cy = current.cells[k] / current.cells_x;
    if (std::abs(cx - qx) > 1 || std::abs(cy - qy) > 1) continue;
    const cv::Mat d(1, 32, CV_8UC1, const_cast<uint8_t*>(current.descriptors[k].data()));
    found.emplace_back(static_cast<int>(cv::norm(q, d, cv::NORM_HAMMING)), static_cast<int>(k));
  }
  std::sort(found.begin(), found.end());
  hoofr::MatchResult r;
  r.candidates = static_cast<uint32_t>(found.size());
  if (!found.empty()) {
    r.best_distance = static_cast<uint16_t>(found[0].first);
    r.best_index = static_cast<uint16_t>(found[0].second);
  }
  if (found.size() > 1) r.second_distance = static_cast<uint16_t>(found[1].first);
  return r;
}

}  // namespace

TEST(HoofrMatchCore, EqualsABruteForceOnRandomTablesWithEmptyAndFullCells) {
  std::mt19937 random(16);
  size_t queries = 0, ties = 0;
  for (int round = 0; round < 8; ++round) {
    const MatchTable previous = random_table(random, 24, 14),
                     current = random_table(random, 24, 14);
    const auto results = hoofr::match(previous, current);
    ASSERT_EQ(results.size(), previous.descriptors.size());
    for (size_t q = 0; q < results.size(); ++q) {
      const auto want = brute_force(previous.descriptors[q], previous.cells[q], current);
      ASSERT_EQ(results[q], want) << "round " << round << " query " << q;
      ties += want.candidates > 1 && want.second_distance == want.best_distance;
      ++queries;
    }
  }
  EXPECT_GT(queries, 10000u);
  EXPECT_GT(ties, 100u);  // the planted repeats reach the best of many queries
}

TEST(HoofrMatchCore, ANewBestPushesTheOldBestToSecondAndTiesKeepTheFirst) {
  // One cell, candidates at distances 5, 3, 3, 4, 1 in index order: the
  // best moves 5 -> 3 -> 1 (index 4), the second 5 -> 3 (pushed) stays 3.
  MatchTable current;
  current.cells_x = 1;
  current.cells_y = 1;
  MatchDescriptor query{};
  for (int distance : {5, 3, 3, 4, 1}) {
    MatchDescriptor d{};
    for (int bit = 0; bit < distance; ++bit)
      d[static_cast<size_t>(bit / 8)] |= uint8_t(1u << (bit % 8));
    current.descriptors.push_back(d);
    current.cells.push_back(0);
  }
  current.cell_start = {0, 5};
  const auto r = hoofr::match_one(query, 0, current);
  EXPECT_EQ(r.best_distance, 1);
  EXPECT_EQ(r.best_index, 4);
  EXPECT_EQ(r.second_distance, 3);
  EXPECT_EQ(r.candidates, 5u);
  // Two at the least distance: the first is the best, the second equals it.
  current.descriptors.resize(3);
  current.cells.resize(3);
  current.cell_start = {0, 3};
  const auto tie = hoofr::match_one(query, 0, current);
  EXPECT_EQ(tie.best_index, 1);
  EXPECT_EQ(tie.best_distance, 3);
  EXPECT_EQ(tie.second_distance, 3);
  // A single candidate: no second; none: no best either.
  current.descriptors.resize(1);
  current.cells.resize(1);
  current.cell_start = {0, 1};
  EXPECT_EQ(hoofr::match_one(query, 0, current).second_distance, hoofr::kNoMatch);
  current.descriptors.clear();
  current.cells.clear();
  current.cell_start = {0, 0};
  const auto none = hoofr::match_one(query, 0, current);
  EXPECT_EQ(none.best_index, hoofr::kNoMatch);
  EXPECT_EQ(none.best_distance, hoofr::kNoMatch);
  EXPECT_EQ(none.candidates, 0u);
}

TEST(HoofrMatchCore, OnlyTheThreeByThreeCellsAroundTheQueryAreCandidates) {
  // A keypoint in every cell of a 5 x 4 grid, all at distance 0 from the
  // query: a query in cell (2, 1) sees the 9 around it, one in a corner 4.
  MatchTable current;
  current.cells_x = 5;
  current.cells_y = 4;
  current.cell_start.push_back(0);
  for (int c = 0; c < 20; ++c) {
    current.descriptors.push_back({});
    current.cells.push_back(static_cast<uint16_t>(c));
    current.cell_start.push_back(static_cast<uint32_t>(c + 1));
  }
  const auto middle = hoofr::match_one({}, 1 * 5 + 2, current);
  EXPECT_EQ(middle.candidates, 9u);
  EXPECT_EQ(middle.best_index, 1u);  // cell (1, 0): the first of the 3 x 3 in raster order
  EXPECT_EQ(hoofr::match_one({}, 0, current).candidates, 4u);
  EXPECT_EQ(hoofr::match_one({}, 19, current).candidates, 4u);
  EXPECT_EQ(hoofr::match_one({}, 4, current).candidates, 4u);   // top-right corner
  EXPECT_EQ(hoofr::match_one({}, 10, current).candidates, 6u);  // left edge
}
