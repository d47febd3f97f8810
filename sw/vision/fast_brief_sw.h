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

/* The BRIEF-128 descriptor of pixel (x, y), patch pixels outside the image
 * read as the nearest edge pixel. */
void fast_brief_sw_describe(const uint8_t* image, unsigned width, unsigned height, unsigned stride,
                            int x, int y, uint8_t descriptor[16]);

#endif
