/* HOOFR matcher IP driver: give it the two keypoint tables and their cell
 * indexes, start a command, read how it ended. Registers and formats:
 * ip/hoofr_match/regs.h. */
#ifndef SLAMVP_DRIVER_HOOFR_MATCH_H
#define SLAMVP_DRIVER_HOOFR_MATCH_H

#include <stdint.h>

#include "hoofr_match/regs.h"

struct hoofr_match_table {
  uint32_t records; /* the extractor's records, in cell order */
  uint32_t index;   /* their cell index: cells + 1 16-bit offsets */
  unsigned count;
};

int hoofr_match_present(void); /* the ID register reads HOOFR_MATCH_ID_VALUE */
/* Programs a command (queries: the previous frame; candidates: the current)
 * and starts it; `irq`: interrupt when it ends. */
void hoofr_match_start(unsigned cells_x, unsigned cells_y, const struct hoofr_match_table* queries,
                       const struct hoofr_match_table* candidates, uint32_t results, int irq);
uint32_t hoofr_match_status(void); /* HOOFR_MATCH_STATUS_* */
uint32_t hoofr_match_error(void);  /* HOOFR_MATCH_ERROR_* of the last command */
uint32_t hoofr_match_error_address(void);
uint32_t hoofr_match_irq_status(void);
void hoofr_match_clear_irq(uint32_t bits);

#endif
