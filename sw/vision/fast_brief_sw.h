/* FAST-9/16 + BRIEF-128 on the CPU: the same extraction as the FAST + BRIEF
 * IP (ip/fast_brief/README.md), record for record. */
#ifndef SLAMVP_VISION_FAST_BRIEF_SW_H
#define SLAMVP_VISION_FAST_BRIEF_SW_H

#include <stdint.h>

#include "fast_brief.h"

struct fast_brief_sw_result {
  unsigned features; /* records written */
  unsigned dropped;  /* found beyond config->max_features */
};

/* Extracts the features of the grey image (`stride` bytes between rows) into
 * `out` (room for config->max_features records), in raster order, the first
 * max_features kept. `scratch`: width x height 16-bit words. */
struct fast_brief_sw_result fast_brief_sw_extract(const uint8_t* image, unsigned width,
                                                  unsigned height, unsigned stride,
                                                  const struct fast_brief_config* config,
                                                  uint16_t* scratch, struct fast_brief_record* out);

/* FAST-9/16 at threshold t for the pixel at `p`: 9 contiguous circle
 * pixels all brighter than *p + t or all darker than *p - t. `offset`: the
 * circle's 16 offsets for rows `stride` bytes apart (fast_brief_sw_circle). */
void fast_brief_sw_circle(int stride, int offset[16]);

/* 9 contiguous set bits in the 16-bit circle mask, wrapping. */
static inline int fast_brief_sw_arc_of_nine(uint32_t mask) {
  const uint32_t m = mask | (mask << 16);
  uint32_t run = m & (m >> 1);
  run &= run >> 2;
  run &= run >> 4;
  run &= m >> 8;
  return run != 0;
}

/* Inline: it runs at every pixel of a frame. */
static inline int fast_brief_sw_is_corner(const uint8_t* p, const int offset[16], int s, int t) {
  const int v = p[0], hi = v + t, lo = v - t;
  /* Any 9-arc holds two of the pixels 0, 4, 8, 12. */
  const int a = p[3 * s], b = p[3], c = p[-3 * s], d = p[-3];
  const int bright = (a > hi) + (b > hi) + (c > hi) + (d > hi);
  const int dark = (a < lo) + (b < lo) + (c < lo) + (d < lo);
  if (bright < 2 && dark < 2) return 0;
  uint32_t bright_mask = 0, dark_mask = 0;
  for (int k = 0; k < 16; ++k) {
    const int q = p[offset[k]];
    bright_mask |= (uint32_t)(q > hi) << k;
    dark_mask |= (uint32_t)(q < lo) << k;
  }
  return fast_brief_sw_arc_of_nine(bright_mask) || fast_brief_sw_arc_of_nine(dark_mask);
}

/* The BRIEF-128 descriptor of pixel (x, y), patch pixels outside the image
 * read as the nearest edge pixel. */
void fast_brief_sw_describe(const uint8_t* image, unsigned width, unsigned height, unsigned stride,
                            int x, int y, uint8_t descriptor[16]);

#endif
