#include "core.h"

#include <algorithm>
#include <stdexcept>

#include "retina_pattern.h"

namespace hoofr {

namespace {
// 7-tap kernels (README.md "Hessian"): binomial smoothing, its first and
// second derivatives.
constexpr int kSmooth[7] = {1, 6, 15, 20, 15, 6, 1};
constexpr int kFirst[7] = {-1, -4, -5, 0, 5, 4, 1};
constexpr int kSecond[7] = {1, 2, -1, -4, -1, 2, 1};
}  // namespace

int Grid::cell_of(int x, int y) const {
  if (x < border || y < border || x >= width - border || y >= height - border) return -1;
  const int cx = (x - border) * cells_x / (width - 2 * border);
  const int cy = (y - border) * cells_y / (height - 2 * border);
  return cy * cells_x + cx;
}

int Grid::row_begin(int cy) const {
  // The first y with (y - border) * cells_y / (height - 2 * border) >= cy.
  const int rows = height - 2 * border;
  return border + (cy * rows + cells_y - 1) / cells_y;
}

std::string grid_problem(int width, int height, const Config& c) {
  const int w = width - 2 * c.border, h = height - 2 * c.border;
  if (w < c.cells_x || h < c.cells_y) {
    return std::to_string(width) + "x" + std::to_string(height) + " leaves " +
           std::to_string(std::max(w, 0)) + "x" + std::to_string(std::max(h, 0)) +
           " pixels inside the " + std::to_string(c.border) + "-pixel border, fewer than the " +
           std::to_string(c.cells_x) + "x" + std::to_string(c.cells_y) + " cells";
  }
  return {};
}

Grid grid_of(int width, int height, const Config& c) {
  const std::string problem = grid_problem(width, height, c);
  if (!problem.empty()) throw std::invalid_argument("hoofr: " + problem);
  return Grid{c.border, c.cells_x, c.cells_y, width, height};
}

int64_t hessian_response(const ImageView& image, int x, int y) {
  int64_t dxx = 0, dyy = 0, dxy = 0;
  for (int v = -3; v <= 3; ++v) {
    for (int u = -3; u <= 3; ++u) {
      const int64_t p = image.at(x + u, y + v);
      dxx += p * kSecond[u + 3] * kSmooth[v + 3];
      dyy += p * kSmooth[u + 3] * kSecond[v + 3];
      dxy += p * kFirst[u + 3] * kFirst[v + 3];
    }
  }
  return dxx * dyy - dxy * dxy;
}

Integral::Integral(int w, int h) : width(w), height(h) {
  sums.assign(static_cast<size_t>(width + 1) * static_cast<size_t>(height + 1), 0);
}

Integral::Integral(const ImageView& image) : Integral(image.width, image.height) {
  fill_rows(image, height);
}

void Integral::fill_rows(const ImageView& image, int rows) {
  const size_t row = static_cast<size_t>(width) + 1;
  for (int y = rows_filled; y < std::min(rows, height); ++y) {
    uint32_t line = 0;
    const uint8_t* pixels = image.data + static_cast<size_t>(y) * image.stride;
    uint32_t* above = &sums[static_cast<size_t>(y) * row];
    uint32_t* here = above + row;
    for (int x = 0; x < width; ++x) {
      line += pixels[x];
      here[x + 1] = above[x + 1] + line;
    }
  }
  rows_filled = std::max(rows_filled, std::min(rows, height));
}

uint32_t Integral::box(int x0, int y0, int x1, int y1) const {
  const size_t row = static_cast<size_t>(width) + 1;
  // Wraps modulo 2^32 on the way and ends exact: a box holds < 2^32.
  return sums[(y1 + 1) * row + (x1 + 1)] - sums[y0 * row + (x1 + 1)] - sums[(y1 + 1) * row + x0] +
         sums[y0 * row + x0];
}

Descriptor retina_descriptor(const Integral& integral, int x, int y) {
  uint64_t sum[HOOFR_RETINA_POINTS], area[HOOFR_RETINA_POINTS];
  for (int p = 0; p < HOOFR_RETINA_POINTS; ++p) {
    const int px = x + hoofr_retina_points[p][0], py = y + hoofr_retina_points[p][1];
    const int h = hoofr_retina_points[p][2];
    sum[p] = integral.box(px - h, py - h, px + h, py + h);
    area[p] = static_cast<uint64_t>(2 * h + 1) * static_cast<uint64_t>(2 * h + 1);
  }
  Descriptor d{};
  for (int k = 0; k < HOOFR_RETINA_PAIRS; ++k) {
    const int i = hoofr_retina_pairs[k][0], j = hoofr_retina_pairs[k][1];
    if (sum[i] * area[j] >= sum[j] * area[i]) d[k / 8] |= static_cast<uint8_t>(1u << (k % 8));
  }
  return d;
}

void extract_cell_row(const ImageView& image, const Integral& integral, const Grid& grid,
                      const Config& config, int cy, std::vector<Keypoint>& out,
                      CellRowCounts* counts) {
  // Bucketing: each cell's first per_cell corners in raster order.
  std::vector<std::vector<Keypoint>> cells(static_cast<size_t>(grid.cells_x));
  CellRowCounts found;
  std::vector<bool> full(static_cast<size_t>(grid.cells_x), false);
  for (int y = grid.row_begin(cy); y < grid.row_end(cy); ++y) {
    for (int x = grid.border; x < grid.width - grid.border; ++x) {
      if (fast_brief::fast_score(image, x, y) < config.threshold) continue;
      ++found.corners;
      const int c = grid.cell_of(x, y);
      std::vector<Keypoint>& cell = cells[static_cast<size_t>(c % grid.cells_x)];
      if (static_cast<int>(cell.size()) >= config.per_cell) {
        full[static_cast<size_t>(c % grid.cells_x)] = true;
        continue;
      }
      cell.push_back(Keypoint{x, y, c, hessian_response(image, x, y), {}});
    }
  }
  for (size_t c = 0; c < cells.size(); ++c) {
    std::vector<Keypoint>& cell = cells[c];
    found.full_cells += full[c];
    // Top-K by response; equal responses: the earlier in raster order.
    if (static_cast<int>(cell.size()) > config.top_k) {
      std::vector<Keypoint> ranked = cell;
      std::stable_sort(ranked.begin(), ranked.end(), [](const Keypoint& a, const Keypoint& b) {
        return a.response > b.response;
      });
      ranked.resize(static_cast<size_t>(config.top_k));
      std::stable_sort(ranked.begin(), ranked.end(), [](const Keypoint& a, const Keypoint& b) {
        return a.y != b.y ? a.y < b.y : a.x < b.x;
      });
      cell = std::move(ranked);
    }
    for (Keypoint& k : cell) {
      k.descriptor = retina_descriptor(integral, k.x, k.y);
      out.push_back(k);
    }
  }
  if (counts) *counts = found;
}

std::vector<Keypoint> extract(const ImageView& image, const Config& config,
                              std::vector<uint32_t>* cell_start) {
  const Grid grid = grid_of(image.width, image.height, config);
  const Integral integral(image);
  std::vector<Keypoint> out;
  for (int cy = 0; cy < grid.cells_y; ++cy)
    extract_cell_row(image, integral, grid, config, cy, out);
  if (cell_start) {
    cell_start->assign(static_cast<size_t>(grid.cells()) + 1, 0);
    for (const Keypoint& k : out) ++(*cell_start)[static_cast<size_t>(k.cell) + 1];
    for (size_t c = 1; c < cell_start->size(); ++c) (*cell_start)[c] += (*cell_start)[c - 1];
  }
  return out;
}

}  // namespace hoofr
