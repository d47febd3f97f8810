// The HOOFR matcher (seed 000, ../shared/ALGORITHMS.md; our choices in
// README.md) as plain C++: each keypoint of the previous frame (a query)
// against the current frame's keypoints in the 3 x 3 cells around its cell,
// by Hamming distance of their 256-bit descriptors. No threshold: software
// applies its threshold and ratio test to the best and second best.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace hoofr {

using MatchDescriptor = std::array<uint8_t, 32>;

// A frame's keypoints as the matcher reads them: descriptors in cell order
// and the per-cell index (cells + 1 offsets: cell c holds [start[c], start[c + 1])).
struct MatchTable {
  int cells_x = 24, cells_y = 14;
  std::vector<MatchDescriptor> descriptors;
  std::vector<uint16_t> cells;       // each keypoint's cell
  std::vector<uint32_t> cell_start;  // cells_x * cells_y + 1 entries
};

constexpr uint16_t kNoMatch = 0xFFFF;  // index or distance when there is none

struct MatchResult {
  uint16_t best_index = kNoMatch;  // into the current frame's keypoints
  uint16_t best_distance = kNoMatch;
  uint16_t second_distance = kNoMatch;  // kNoMatch: fewer than two candidates
  uint32_t candidates = 0;              // comparisons made for this query
  bool operator==(const MatchResult& o) const {
    return best_index == o.best_index && best_distance == o.best_distance &&
           second_distance == o.second_distance && candidates == o.candidates;
  }
};

int hamming(const MatchDescriptor& a, const MatchDescriptor& b);

// Candidates are visited in index order (the 3 x 3 cells in raster order,
// each cell's keypoints in order); a distance below the best makes it the
// best and the old best the second; one not below the best but below the
// second becomes the second. So the best is the lowest index at the least
// distance, and two candidates at the least distance give second == best.
MatchResult match_one(const MatchDescriptor& query, int query_cell, const MatchTable& current);
std::vector<MatchResult> match(const MatchTable& previous, const MatchTable& current);

}  // namespace hoofr
