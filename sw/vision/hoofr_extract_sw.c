#include "hoofr_extract_sw.h"

#include <string.h>

#include "fast_brief_sw.h"
#include "hoofr_extract/retina_pattern.h"

/* 7-tap kernels (ip/hoofr_extract/README.md "Hessian"). */
static const int smooth[7] = {1, 6, 15, 20, 15, 6, 1};
static const int first[7] = {-1, -4, -5, 0, 5, 4, 1};
static const int second[7] = {1, 2, -1, -4, -1, 2, 1};

static int64_t hessian(const uint8_t* image, int stride, int x, int y) {
  int64_t dxx = 0, dyy = 0, dxy = 0;
  for (int v = 0; v < 7; ++v) {
    const uint8_t* row = image + (y + v - 3) * stride + x - 3;
    int32_t sx2 = 0, ss = 0, s1 = 0; /* the row through d2, s and d1 */
    for (int u = 0; u < 7; ++u) {
      sx2 += row[u] * second[u];
      ss += row[u] * smooth[u];
      s1 += row[u] * first[u];
    }
    dxx += (int64_t)sx2 * smooth[v];
    dyy += (int64_t)ss * second[v];
    dxy += (int64_t)s1 * first[v];
  }
  return dxx * dyy - dxy * dxy;
}

/* The integral image: (width + 1) x (height + 1) sums, row 0 and column 0 zero. */
static void integral(const uint8_t* image, unsigned w, unsigned h, unsigned stride,
                     uint32_t* sums) {
  const unsigned row = w + 1;
  memset(sums, 0, row * sizeof *sums);
  for (unsigned y = 0; y < h; ++y) {
    uint32_t line = 0;
    const uint8_t* p = image + y * stride;
    uint32_t* above = sums + y * row;
    uint32_t* here = above + row;
    here[0] = 0;
    for (unsigned x = 0; x < w; ++x) {
      line += p[x];
      here[x + 1] = above[x + 1] + line;
    }
  }
}

static void describe(const uint32_t* sums, unsigned w, int x, int y,
                     uint8_t descriptor[HOOFR_DESCRIPTOR_BYTES]) {
  const unsigned row = w + 1;
  uint64_t sum[HOOFR_RETINA_POINTS], area[HOOFR_RETINA_POINTS];
  for (int p = 0; p < HOOFR_RETINA_POINTS; ++p) {
    const int h = hoofr_retina_points[p][2];
    const int x0 = x + hoofr_retina_points[p][0] - h, x1 = x + hoofr_retina_points[p][0] + h;
    const int y0 = y + hoofr_retina_points[p][1] - h, y1 = y + hoofr_retina_points[p][1] + h;
    /* Wraps modulo 2^32 on the way and ends exact: a box holds < 2^32. */
    sum[p] = (uint32_t)(sums[(y1 + 1) * row + (x1 + 1)] - sums[y0 * row + (x1 + 1)] -
                        sums[(y1 + 1) * row + x0] + sums[y0 * row + x0]);
    area[p] = (uint64_t)(2 * h + 1) * (uint64_t)(2 * h + 1);
  }
  memset(descriptor, 0, HOOFR_DESCRIPTOR_BYTES);
  for (int k = 0; k < HOOFR_RETINA_PAIRS; ++k) {
    const int i = hoofr_retina_pairs[k][0], j = hoofr_retina_pairs[k][1];
    if (sum[i] * area[j] >= sum[j] * area[i]) descriptor[k >> 3] |= (uint8_t)(1u << (k & 7));
  }
}

struct candidate {
  uint16_t x, y;
  int64_t response;
};

uint32_t hoofr_extract_sw_scratch_bytes(unsigned width, unsigned height,
                                        const struct hoofr_extract_config* c) {
  const uint32_t sums = (width + 1) * (height + 1) * 4u;
  return ((sums + 7u) & ~7u) + c->cells_x * (c->per_cell * (uint32_t)sizeof(struct candidate) + 4u);
}

struct hoofr_extract_result hoofr_extract_sw(const uint8_t* image, unsigned width, unsigned height,
                                             unsigned stride, const struct hoofr_extract_config* c,
                                             void* scratch, struct hoofr_record* out) {
  struct hoofr_extract_result result = {0, 0, 0, 0};
  const int w = (int)width, h = (int)height, s = (int)stride, border = (int)c->border;
  const int cols = w - 2 * border, rows = h - 2 * border;
  const int cells_x = (int)c->cells_x, cells_y = (int)c->cells_y, per_cell = (int)c->per_cell;
  const int t = c->threshold > 255 ? 255 : (int)c->threshold;
  uint32_t* sums = (uint32_t*)scratch;
  struct candidate* cells =
      (struct candidate*)((uint8_t*)scratch + (((width + 1) * (height + 1) * 4u + 7u) & ~7u));
  uint8_t* found = (uint8_t*)(cells + cells_x * per_cell); /* per cell: candidates kept */
  uint8_t* full = found + cells_x;                         /* per cell: corners dropped */
  integral(image, width, height, stride, sums);
  int offset[16];
  fast_brief_sw_circle(s, offset);
  for (int cy = 0; cy < cells_y; ++cy) {
    const int y_begin = border + (cy * rows + cells_y - 1) / cells_y;
    const int y_end = border + ((cy + 1) * rows + cells_y - 1) / cells_y;
    memset(found, 0, (size_t)cells_x);
    memset(full, 0, (size_t)cells_x);
    /* Bucketing: each cell's first per_cell corners in raster order. */
    for (int y = y_begin; y < y_end; ++y) {
      const uint8_t* row = image + y * s;
      for (int x = border; x < w - border; ++x) {
        if (!fast_brief_sw_is_corner(row + x, offset, s, t)) continue;
        ++result.corners;
        const int cx = (x - border) * cells_x / cols;
        if (found[cx] >= per_cell) {
          full[cx] = 1;
          continue;
        }
        struct candidate* k = &cells[cx * per_cell + found[cx]++];
        k->x = (uint16_t)x;
        k->y = (uint16_t)y;
        k->response = hessian(image, s, x, y);
      }
    }
    /* Per cell: the top_k highest responses (equal ones: the earlier), in raster order. */
    for (int cx = 0; cx < cells_x; ++cx) {
      result.full_cells += full[cx];
      const struct candidate* k = &cells[cx * per_cell];
      for (int i = 0; i < found[cx]; ++i) {
        int rank = 0;
        for (int j = 0; j < found[cx]; ++j)
          rank += k[j].response > k[i].response || (k[j].response == k[i].response && j < i);
        if (rank >= (int)c->top_k) continue;
        if (result.keypoints >= c->max_keypoints) {
          ++result.dropped;
          continue;
        }
        struct hoofr_record* r = &out[result.keypoints++];
        memset(r, 0, sizeof *r);
        r->x = k[i].x;
        r->y = k[i].y;
        r->cell = (uint16_t)(cy * cells_x + cx);
        r->kind = HOOFR_KIND_KEYPOINT;
        r->u.keypoint.response = k[i].response;
        describe(sums, width, k[i].x, k[i].y, r->u.keypoint.descriptor);
      }
    }
  }
  return result;
}
