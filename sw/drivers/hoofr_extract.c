#include "hoofr_extract.h"

#include "dma.h"
#include "mmio.h"

#define REG(offset) MMIO32(SLAMVP_HOOFR_EXTRACT_BASE, (offset))

int hoofr_extract_present(void) {
  return REG(HOOFR_EXTRACT_ID) == HOOFR_EXTRACT_ID_VALUE;
}

void hoofr_extract_read_config(struct hoofr_extract_config* config) {
  const uint32_t grid = REG(HOOFR_EXTRACT_GRID);
  config->threshold = REG(HOOFR_EXTRACT_THRESHOLD);
  config->cells_x = HOOFR_GRID_CELLS_X(grid);
  config->cells_y = HOOFR_GRID_CELLS_Y(grid);
  config->per_cell = HOOFR_GRID_PER_CELL(grid);
  config->border = HOOFR_GRID_BORDER(grid);
  config->top_k = REG(HOOFR_EXTRACT_TOP_K);
  config->max_keypoints = REG(HOOFR_EXTRACT_MAX_KEYPOINTS);
}

void hoofr_extract_start(const struct hoofr_extract_config* config, uint32_t irq_enables) {
  REG(HOOFR_EXTRACT_THRESHOLD) = config->threshold;
  REG(HOOFR_EXTRACT_TOP_K) = config->top_k;
  REG(HOOFR_EXTRACT_MAX_KEYPOINTS) = config->max_keypoints;
  REG(HOOFR_EXTRACT_IRQ_STATUS) = HOOFR_EXTRACT_IRQ_FRAME | HOOFR_EXTRACT_IRQ_OVERFLOW;
  REG(HOOFR_EXTRACT_CONTROL) = HOOFR_EXTRACT_CONTROL_ENABLE | irq_enables;
}

uint32_t hoofr_extract_irq_status(void) {
  return REG(HOOFR_EXTRACT_IRQ_STATUS);
}

void hoofr_extract_clear_irq(uint32_t bits) {
  REG(HOOFR_EXTRACT_IRQ_STATUS) = bits;
}

void hoofr_extract_arm(uint32_t buffer, unsigned capacity) {
  dma_simple(DMA_CHANNEL_S2MM, buffer, capacity * HOOFR_RECORD_BYTES);
}

const struct hoofr_record* hoofr_extract_list_end(uint32_t buffer) {
  const uint32_t bytes = dma_simple_length(DMA_CHANNEL_S2MM);
  if (bytes < HOOFR_RECORD_BYTES || bytes % HOOFR_RECORD_BYTES) return 0;
  const struct hoofr_record* end =
      (const struct hoofr_record*)(uintptr_t)(buffer + bytes - HOOFR_RECORD_BYTES);
  if (end->kind != HOOFR_KIND_END || end->u.end.keypoints != bytes / HOOFR_RECORD_BYTES - 1)
    return 0;
  return end;
}
