#include "hoofr_match.h"

#include "mmio.h"

#define REG(offset) MMIO32(SLAMVP_HOOFR_MATCH_BASE, (offset))

int hoofr_match_present(void) {
  return REG(HOOFR_MATCH_ID) == HOOFR_MATCH_ID_VALUE;
}

void hoofr_match_start(unsigned cells_x, unsigned cells_y, const struct hoofr_match_table* queries,
                       const struct hoofr_match_table* candidates, uint32_t results, int irq) {
  REG(HOOFR_MATCH_GRID) = HOOFR_MATCH_GRID_VALUE(cells_x, cells_y);
  REG(HOOFR_MATCH_QUERY_TABLE) = queries->records;
  REG(HOOFR_MATCH_QUERY_INDEX) = queries->index;
  REG(HOOFR_MATCH_QUERY_COUNT) = queries->count;
  REG(HOOFR_MATCH_CANDIDATE_TABLE) = candidates->records;
  REG(HOOFR_MATCH_CANDIDATE_INDEX) = candidates->index;
  REG(HOOFR_MATCH_CANDIDATE_COUNT) = candidates->count;
  REG(HOOFR_MATCH_RESULTS) = results;
  REG(HOOFR_MATCH_IRQ_STATUS) = HOOFR_MATCH_IRQ_DONE | HOOFR_MATCH_IRQ_ERROR;
  REG(HOOFR_MATCH_CONTROL) = HOOFR_MATCH_CONTROL_START | (irq ? HOOFR_MATCH_CONTROL_IRQ_DONE : 0u);
}

uint32_t hoofr_match_status(void) {
  return REG(HOOFR_MATCH_STATUS);
}

uint32_t hoofr_match_error(void) {
  return REG(HOOFR_MATCH_ERROR);
}

uint32_t hoofr_match_error_address(void) {
  return REG(HOOFR_MATCH_ERROR_ADDRESS);
}

uint32_t hoofr_match_irq_status(void) {
  return REG(HOOFR_MATCH_IRQ_STATUS);
}

void hoofr_match_clear_irq(uint32_t bits) {
  REG(HOOFR_MATCH_IRQ_STATUS) = bits;
}
