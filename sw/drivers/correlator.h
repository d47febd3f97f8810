/* BRIEF correlator IP driver: load slots, arm them for the next frame, read
 * the results. Registers: ip/correlator/regs.h. */
#ifndef SLAMVP_DRIVER_CORRELATOR_H
#define SLAMVP_DRIVER_CORRELATOR_H

#include <stdint.h>

#include "correlator/regs.h"

struct correlator_slot {
  uint8_t descriptor[16];
  int x0, y0, x1, y1; /* inclusive; may reach outside the image (cut there) */
  int enabled;
};

struct correlator_result {
  int valid;
  unsigned distance;
  int x, y;
};

int correlator_present(void);
unsigned correlator_cores(void);
void correlator_load(unsigned slot, const struct correlator_slot* s);
/* The loaded slots are taken at the next start of frame. */
void correlator_arm(uint32_t irq_enables);
uint32_t correlator_status(void);
uint32_t correlator_irq_status(void);
void correlator_clear_irq(uint32_t bits);
uint32_t correlator_frame(void); /* camera frame of the results */
void correlator_result(unsigned slot, struct correlator_result* r);

#endif
