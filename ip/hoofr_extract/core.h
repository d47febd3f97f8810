// The HOOFR extractor (seed 000, ../shared/ALGORITHMS.md; our choices in
// README.md) as plain C++, no SystemC and no OpenCV: FAST-9/16 without
// non-maximum suppression, bucketing into cells, the 7x7 Hessian response
// with a per-cell top-K, and the 256-bit retina descriptor. The functional
// engine of the IP's model and the reference of its firmware twin.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ip/fast_brief/core.h"

namespace hoofr {

using fast_brief::ImageView;

struct Config {
  int threshold = 7;  // FAST threshold t (a corner has a score >= t)
  int cells_x = 24, cells_y = 14;
  int border = 31;    // pixels left out on every side (the descriptor reaches 30 out)
  int per_cell = 10;  // corners a cell keeps, the first in raster order
  int top_k = 10;     // keypoints a cell keeps, the highest responses
};

// The region [border, size - border) is split into cells_x x cells_y cells:
// a pixel's cell column is (x - border) * cells_x / (width - 2 * border).
struct Grid {
  int border, cells_x, cells_y, width, height;
  int cell_of(int x, int y) const;  // cy * cells_x + cx; -1 outside the region
  int cells() const { return cells_x * cells_y; }
  // The image rows of cell row cy: [row_begin(cy), row_end(cy)).
  int row_begin(int cy) const;
  int row_end(int cy) const { return row_begin(cy + 1); }
};
// Why an image of this size cannot be bucketed (each cell at least a pixel
// wide and high), or "".
std::string grid_problem(int width, int height, const Config& config);
Grid grid_of(int width, int height, const Config& config);

// The 7x7 Hessian response Dxx * Dyy - Dxy^2 at (x, y), with the integer
// kernels of README.md ("Hessian"), in 64 bits.
int64_t hessian_response(const ImageView& image, int x, int y);

using Descriptor = std::array<uint8_t, 32>;
// An integral image: sum(x, y) is the sum of the pixels above and left of
// (x, y), (width + 1) x (height + 1) entries.
struct Integral {
  int width = 0, height = 0;
  int rows_filled = 0;  // image rows summed so far (fill_rows)
  std::vector<uint32_t> sums;
  explicit Integral(const ImageView& image);  // every row
  Integral(int width, int height);            // none yet
  // Sums the image rows [rows_filled, rows) (a stream adds rows as they arrive).
  void fill_rows(const ImageView& image, int rows);
  uint32_t box(int x0, int y0, int x1, int y1) const;  // pixels [x0, x1] x [y0, y1]
};
// The retina descriptor at (x, y), which must lie `border` inside the image:
// bit k (bit k % 8 of byte k / 8) is 1 when the box mean of pair k's first
// point is at least its second's (compared exactly: sum_i * area_j >= sum_j * area_i).
Descriptor retina_descriptor(const Integral& integral, int x, int y);

struct Keypoint {
  int x, y;
  int cell;
  int64_t response;
  Descriptor descriptor;
  bool operator==(const Keypoint& o) const {
    return x == o.x && y == o.y && cell == o.cell && response == o.response &&
           descriptor == o.descriptor;
  }
};

// The farthest a keypoint's inputs reach from it, in rows or columns: the
// descriptor's outer boxes (ring 0: 20 px out, half-size 10). FAST and the
// Hessian reach 3.
constexpr int kDescriptorReach = 30;

// What a cell row's extraction found besides its keypoints.
struct CellRowCounts {
  uint32_t corners = 0;     // FAST corners in the row's cells
  uint32_t full_cells = 0;  // cells that found more than per_cell corners (the rest dropped)
};

// The keypoints of cell row cy, appended to `out` in extract's order. Needs
// the image's rows up to grid.row_end(cy) - 1 + kDescriptorReach, and the
// integral of those rows.
void extract_cell_row(const ImageView& image, const Integral& integral, const Grid& grid,
                      const Config& config, int cy, std::vector<Keypoint>& out,
                      CellRowCounts* counts = nullptr);

// The frame's keypoints, cell by cell in raster order of the cells, within a
// cell in raster order. `cell_start` (if given) gets cells() + 1 offsets:
// the keypoints of cell c are [cell_start[c], cell_start[c + 1]).
std::vector<Keypoint> extract(const ImageView& image, const Config& config,
                              std::vector<uint32_t>* cell_start = nullptr);

}  // namespace hoofr
