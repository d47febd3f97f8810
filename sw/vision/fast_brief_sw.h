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
int fast_brief_sw_is_corner(const uint8_t* p, const int offset[16], int stride, int t);

/* The BRIEF-128 descriptor of pixel (x, y), patch pixels outside the image
 * read as the nearest edge pixel. */
void fast_brief_sw_describe(const uint8_t* image, unsigned width, unsigned height, unsigned stride,
                            int x, int y, uint8_t descriptor[16]);

#endif
