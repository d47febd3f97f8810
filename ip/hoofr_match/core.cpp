#include "core.h"

#include <stdexcept>
#include <string>

namespace hoofr {

int hamming(const MatchDescriptor& a, const MatchDescriptor& b) {
  int d = 0;
  for (size_t i = 0; i < a.size(); ++i) d += __builtin_popcount(static_cast<unsigned>(a[i] ^ b[i]));
  return d;
}

MatchResult match_one(const MatchDescriptor& query, int query_cell, const MatchTable& current) {
  MatchResult r;
  const int cx = query_cell % current.cells_x, cy = query_cell / current.cells_x;
  for (int y = cy - 1; y <= cy + 1; ++y) {
    if (y < 0 || y >= current.cells_y) continue;
    for (int x = cx - 1; x <= cx + 1; ++x) {
      if (x < 0 || x >= current.cells_x) continue;
      const size_t cell = static_cast<size_t>(y * current.cells_x + x);
      for (uint32_t k = current.cell_start[cell]; k < current.cell_start[cell + 1]; ++k) {
        const auto d = static_cast<uint16_t>(hamming(query, current.descriptors[k]));
        ++r.candidates;
        if (d < r.best_distance) {
          r.second_distance = r.best_distance;
          r.best_distance = d;
          r.best_index = static_cast<uint16_t>(k);
        } else if (d < r.second_distance) {
          r.second_distance = d;
        }
      }
    }
  }
  return r;
}

std::vector<MatchResult> match(const MatchTable& previous, const MatchTable& current) {
  const size_t cells = static_cast<size_t>(current.cells_x * current.cells_y);
  if (current.cell_start.size() != cells + 1 ||
      current.cell_start.back() != current.descriptors.size())
    throw std::invalid_argument(
        "hoofr match: the current frame's cell index does not cover its keypoints");
  if (current.descriptors.size() >= kNoMatch)
    throw std::invalid_argument("hoofr match: more than 65534 keypoints in a frame");
  if (previous.cells.size() != previous.descriptors.size())
    throw std::invalid_argument("hoofr match: the previous frame's keypoints lack their cells");
  for (uint16_t c : previous.cells)
    if (c >= cells)
      throw std::invalid_argument("hoofr match: a query's cell " + std::to_string(c) +
                                  " is outside the grid");
  std::vector<MatchResult> out;
  out.reserve(previous.descriptors.size());
  for (size_t q = 0; q < previous.descriptors.size(); ++q)
    out.push_back(match_one(previous.descriptors[q], previous.cells[q], current));
  return out;
}

}  // namespace hoofr
