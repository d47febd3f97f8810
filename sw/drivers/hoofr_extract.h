/* HOOFR extractor IP driver: read its settings and grid, start it, arm the
 * AXI DMA's S2MM channel for a frame's keypoint list, check the list the DMA
 * wrote. Registers and records: ip/hoofr_extract/regs.h. */
#ifndef SLAMVP_DRIVER_HOOFR_EXTRACT_H
#define SLAMVP_DRIVER_HOOFR_EXTRACT_H

#include <stdint.h>

#include "hoofr_extract/regs.h"

/* The extraction's settings: the IP's registers, which the software twin
 * (sw/vision/hoofr_extract_sw.h) takes too. */
struct hoofr_extract_config {
  unsigned threshold; /* FAST threshold, 0..255 */
  unsigned cells_x, cells_y;
  unsigned border;        /* at least 31 */
  unsigned per_cell;      /* corners a cell keeps, 1..64 */
  unsigned top_k;         /* keypoints a cell keeps, 1..per_cell */
  unsigned max_keypoints; /* records at most */
};

int hoofr_extract_present(void); /* the ID register reads HOOFR_EXTRACT_ID_VALUE */
/* The IP's settings and grid (after reset: the platform's ips.hoofr_extract),
 * which the software twin takes too. */
void hoofr_extract_read_config(struct hoofr_extract_config* config);
/* Threshold, top-K, max keypoints and the interrupt enables
 * (HOOFR_EXTRACT_CONTROL_IRQ_*), and ENABLE: processing starts at the next frame. */
void hoofr_extract_start(const struct hoofr_extract_config* config, uint32_t irq_enables);
uint32_t hoofr_extract_irq_status(void);
void hoofr_extract_clear_irq(uint32_t bits);

/* One frame's list through the DMA's S2MM channel in simple mode: `buffer`
 * takes up to `capacity` records including the end record. */
void hoofr_extract_arm(uint32_t buffer, unsigned capacity);
/* After the S2MM IOC: the end record of the list in `buffer`, or 0 when the
 * bytes received are not a whole list ending with its end record. */
const struct hoofr_record* hoofr_extract_list_end(uint32_t buffer);

#endif
