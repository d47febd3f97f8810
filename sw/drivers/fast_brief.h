/* FAST + BRIEF extractor IP driver: configure, arm the AXI DMA's S2MM
 * channel for a frame's feature list, read the list the DMA wrote.
 * Registers and records: ip/fast_brief/regs.h. */
#ifndef SLAMVP_DRIVER_FAST_BRIEF_H
#define SLAMVP_DRIVER_FAST_BRIEF_H

#include <stdint.h>

#include "fast_brief/regs.h"

struct fast_brief_config {
  unsigned threshold;    /* 0..255 */
  int nms;               /* 3 x 3 non-maximum suppression */
  unsigned max_features; /* 1..65535 */
};

int fast_brief_present(void); /* the ID register reads FAST_BRIEF_ID_VALUE */
/* The IP's current settings (after reset: the platform's ips.fast_brief values). */
void fast_brief_read_config(struct fast_brief_config* config);
/* Sets threshold, NMS, max features and the interrupt enables
 * (FAST_BRIEF_CONTROL_IRQ_*), and ENABLE: processing starts at the next frame. */
void fast_brief_start(const struct fast_brief_config* config, uint32_t irq_enables);
void fast_brief_stop(void);
uint32_t fast_brief_status(void);
uint32_t fast_brief_irq_status(void);
void fast_brief_clear_irq(uint32_t bits);

/* One frame's list through the DMA's S2MM channel in simple mode (the DMA
 * running with its IOC interrupt enabled): `buffer` takes up to
 * `capacity` records including the end record. */
void fast_brief_arm(uint32_t buffer, unsigned capacity);
/* After the S2MM IOC: the end record of the list in `buffer`, or 0 when the
 * bytes received are not a whole list ending with an end record. */
const struct fast_brief_record* fast_brief_list_end(uint32_t buffer);

#endif
