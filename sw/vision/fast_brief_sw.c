#include "fast_brief_sw.h"

#include <string.h>

#include "fast_brief/brief_pattern.h"

/* The circle of radius 3, k = 0..15, in the IP's (and OpenCV's) order. */
static const int circle_dx[16] = {0, 1, 2, 3, 3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1};
static const int circle_dy[16] = {3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1, 0, 1, 2, 3};

static int min2(int a, int b) {
  return a < b ? a : b;
}

/* The score: the best 9-arc's smallest |difference| on one side, minus 1. */
static int score_of(const int d[16]) {
  int dark[32], bright[32], dark4[28], bright4[28];
  for (int k = 0; k < 32; ++k) {
    dark[k] = d[k & 15];
    bright[k] = -d[k & 15];
  }
  for (int k = 0; k < 28; ++k) {
    dark4[k] = min2(min2(dark[k], dark[k + 1]), min2(dark[k + 2], dark[k + 3]));
    bright4[k] = min2(min2(bright[k], bright[k + 1]), min2(bright[k + 2], bright[k + 3]));
  }
  int best = -1000;
  for (int k = 0; k < 16; ++k) {
    const int a = min2(min2(dark4[k], dark4[k + 4]), dark[k + 8]);
    const int b = min2(min2(bright4[k], bright4[k + 4]), bright[k + 8]);
    if (a > best) best = a;
    if (b > best) best = b;
  }
  return best - 1;
}

void fast_brief_sw_circle(int stride, int offset[16]) {
  for (int k = 0; k < 16; ++k) offset[k] = circle_dy[k] * stride + circle_dx[k];
}

static int clamp(int v, int lo, int hi) {
  return v < lo ? lo : v > hi ? hi : v;
}

void fast_brief_sw_describe(const uint8_t* image, unsigned w, unsigned h, unsigned stride, int x,
                            int y, uint8_t descriptor[16]) {
  const int width = (int)w, height = (int)h;
  memset(descriptor, 0, 16);
  const int inside = x >= 4 && y >= 4 && x < width - 4 && y < height - 4;
  for (int m = 0; m < BRIEF_PAIRS; ++m) {
    const signed char* p = brief_pattern[m];
    int x0 = x + p[0], y0 = y + p[1], x1 = x + p[2], y1 = y + p[3];
    if (!inside) { /* the patch's pixels outside the image read as the nearest edge pixel */
      x0 = clamp(x0, 0, width - 1);
      x1 = clamp(x1, 0, width - 1);
      y0 = clamp(y0, 0, height - 1);
      y1 = clamp(y1, 0, height - 1);
    }
    if (image[y0 * (int)stride + x0] < image[y1 * (int)stride + x1])
      descriptor[m >> 3] |= (uint8_t)(1u << (m & 7));
  }
}

struct fast_brief_sw_result fast_brief_sw_extract(const uint8_t* image, unsigned width,
                                                  unsigned height, unsigned stride,
                                                  const struct fast_brief_config* config,
                                                  uint16_t* scratch,
                                                  struct fast_brief_record* out) {
  struct fast_brief_sw_result result = {0, 0};
  const int w = (int)width, h = (int)height, s = (int)stride;
  const int t = config->threshold > 255 ? 255 : (int)config->threshold;
  if (w < 7 || h < 7) return result;
  int offset[16];
  fast_brief_sw_circle(s, offset);
  /* Scores: a corner's word is 0x100 | score, anything else 0. */
  memset(scratch, 0, (size_t)w * (size_t)h * sizeof *scratch);
  for (int y = 3; y < h - 3; ++y) {
    const uint8_t* row = image + y * s;
    uint16_t* scores = scratch + y * w;
    for (int x = 3; x < w - 3; ++x) {
      const uint8_t* p = row + x;
      if (!fast_brief_sw_is_corner(p, offset, s, t)) continue;
      int diff[16];
      for (int k = 0; k < 16; ++k) diff[k] = p[0] - p[offset[k]];
      scores[x] = (uint16_t)(0x100 | (unsigned)score_of(diff));
    }
  }
  /* Non-maximum suppression (strictly greater than the 8 neighbours, a
   * non-corner counting 0), then the descriptors, in raster order. */
  for (int y = 3; y < h - 3; ++y) {
    for (int x = 3; x < w - 3; ++x) {
      const uint16_t* c = scratch + y * w + x;
      if (!(*c & 0x100)) continue;
      const int score = *c & 0xFF;
      if (config->nms) {
        int greatest = 1;
        for (int dy = -1; dy <= 1 && greatest; ++dy)
          for (int dx = -1; dx <= 1 && greatest; ++dx)
            if ((dx || dy) && (c[dy * w + dx] & 0xFF) >= score) greatest = 0;
        if (!greatest) continue;
      }
      if (result.features >= config->max_features) {
        ++result.dropped;
        continue;
      }
      struct fast_brief_record* r = &out[result.features++];
      r->x = (uint16_t)x;
      r->y = (uint16_t)y;
      r->score = (uint8_t)score;
      r->kind = FAST_BRIEF_KIND_FEATURE;
      r->flags = 0;
      fast_brief_sw_describe(image, width, height, stride, x, y, r->u.descriptor);
    }
  }
  return result;
}
