/* The HOOFR extractor on the CPU: the same extraction as the HOOFR
 * extractor IP (ip/hoofr_extract/README.md), record for record: FAST-9/16
 * without suppression, bucketing into cells, the 7 x 7 Hessian, the
 * per-cell top-K and the 256-bit retina descriptor. Plain C; the host
 * builds it too (tests/unit/test_hoofr_sw.cpp). */
#ifndef SLAMVP_VISION_HOOFR_EXTRACT_SW_H
#define SLAMVP_VISION_HOOFR_EXTRACT_SW_H

#include <stdint.h>

#include "hoofr_extract.h" /* the settings, the records */

struct hoofr_extract_result {
  unsigned keypoints;  /* records written */
  unsigned corners;    /* FAST corners in the cells */
  unsigned full_cells; /* cells that found more than per_cell corners */
  unsigned dropped;    /* beyond max_keypoints */
};

/* The scratch memory hoofr_extract_sw needs for a width x height frame:
 * the integral image and a cell row's candidates. */
uint32_t hoofr_extract_sw_scratch_bytes(unsigned width, unsigned height,
                                        const struct hoofr_extract_config* config);

/* Extracts the keypoints of the grey image (`stride` bytes between rows)
 * into `out` (room for config->max_keypoints records), cell by cell in
 * raster order of the cells, within a cell in raster order. `scratch`:
 * hoofr_extract_sw_scratch_bytes, 8-byte aligned. The frame must leave a
 * pixel per cell inside the border. */
struct hoofr_extract_result hoofr_extract_sw(const uint8_t* image, unsigned width, unsigned height,
                                             unsigned stride,
                                             const struct hoofr_extract_config* config,
                                             void* scratch, struct hoofr_record* out);

#endif
