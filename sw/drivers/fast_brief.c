#include "fast_brief.h"

#include "dma.h"
#include "mmio.h"


int fast_brief_present(void) {
  return MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_ID) == FAST_BRIEF_ID_VALUE;
}

void fast_brief_read_config(struct fast_brief_config* config) {
  config->threshold = MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_THRESHOLD);
  config->nms = (MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_CONTROL) & FAST_BRIEF_CONTROL_NMS) != 0;
  config->max_features = MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_MAX_FEATURES);
}

void fast_brief_start(const struct fast_brief_config* config, uint32_t irq_enables) {
  MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_THRESHOLD) = config->threshold;
  MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_MAX_FEATURES) = config->max_features;
  MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_IRQ_STATUS) = FAST_BRIEF_IRQ_FRAME | FAST_BRIEF_IRQ_OVERFLOW;
  MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_CONTROL) =
      FAST_BRIEF_CONTROL_ENABLE | (config->nms ? FAST_BRIEF_CONTROL_NMS : 0u) | irq_enables;
}

void fast_brief_stop(void) {
  MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_CONTROL) = MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_CONTROL) & ~FAST_BRIEF_CONTROL_ENABLE;
}

uint32_t fast_brief_status(void) {
  return MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_STATUS);
}

uint32_t fast_brief_irq_status(void) {
  return MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_IRQ_STATUS);
}

void fast_brief_clear_irq(uint32_t bits) {
  MMIO32(SLAMVP_FAST_BRIEF_BASE, FAST_BRIEF_IRQ_STATUS) = bits;
}

void fast_brief_arm(uint32_t buffer, unsigned capacity) {
  dma_simple(DMA_CHANNEL_S2MM, buffer, capacity * FAST_BRIEF_RECORD_BYTES);
}

const struct fast_brief_record* fast_brief_list_end(uint32_t buffer) {
  const uint32_t bytes = dma_simple_length(DMA_CHANNEL_S2MM);
  if (bytes < FAST_BRIEF_RECORD_BYTES || bytes % FAST_BRIEF_RECORD_BYTES) return 0;
  const struct fast_brief_record* end =
      (const struct fast_brief_record*)(uintptr_t)(buffer + bytes - FAST_BRIEF_RECORD_BYTES);
  if (end->kind != FAST_BRIEF_KIND_END ||
      end->u.end.features != bytes / FAST_BRIEF_RECORD_BYTES - 1)
    return 0;
  return end;
}
