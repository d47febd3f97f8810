#include "correlator.h"

#include <string.h>

#include "mmio.h"


static uint32_t pack(int x, int y) {
  return (uint32_t)(uint16_t)(int16_t)x | ((uint32_t)(uint16_t)(int16_t)y << 16);
}

int correlator_present(void) {
  return MMIO32(SLAMVP_CORRELATOR_BASE, CORR_ID) == CORR_ID_VALUE;
}

unsigned correlator_cores(void) {
  return MMIO32(SLAMVP_CORRELATOR_BASE, CORR_CORES);
}

void correlator_load(unsigned slot, const struct correlator_slot* s) {
  for (unsigned k = 0; k < 4; ++k) {
    uint32_t word;
    memcpy(&word, s->descriptor + 4 * k, 4);
    MMIO32(SLAMVP_CORRELATOR_BASE, CORR_SLOT(slot) + CORR_SLOT_DESCRIPTOR(k)) = word;
  }
  MMIO32(SLAMVP_CORRELATOR_BASE, CORR_SLOT(slot) + CORR_SLOT_TOP_LEFT) = pack(s->x0, s->y0);
  MMIO32(SLAMVP_CORRELATOR_BASE, CORR_SLOT(slot) + CORR_SLOT_BOTTOM_RIGHT) = pack(s->x1, s->y1);
  MMIO32(SLAMVP_CORRELATOR_BASE, CORR_SLOT(slot) + CORR_SLOT_CONTROL) = s->enabled ? CORR_SLOT_ENABLE : 0u;
}

void correlator_arm(uint32_t irq_enables) {
  MMIO32(SLAMVP_CORRELATOR_BASE, CORR_CONTROL) = CORR_CONTROL_ARM | irq_enables;
}

uint32_t correlator_status(void) {
  return MMIO32(SLAMVP_CORRELATOR_BASE, CORR_STATUS);
}

uint32_t correlator_irq_status(void) {
  return MMIO32(SLAMVP_CORRELATOR_BASE, CORR_IRQ_STATUS);
}

void correlator_clear_irq(uint32_t bits) {
  MMIO32(SLAMVP_CORRELATOR_BASE, CORR_IRQ_STATUS) = bits;
}

uint32_t correlator_frame(void) {
  return MMIO32(SLAMVP_CORRELATOR_BASE, CORR_FRAME_ID);
}

void correlator_result(unsigned slot, struct correlator_result* r) {
  const uint32_t v = MMIO32(SLAMVP_CORRELATOR_BASE, CORR_SLOT(slot) + CORR_SLOT_RESULT);
  const uint32_t xy = MMIO32(SLAMVP_CORRELATOR_BASE, CORR_SLOT(slot) + CORR_SLOT_RESULT_XY);
  r->valid = (v & CORR_RESULT_VALID) != 0;
  r->distance = v & 0xFFu;
  r->x = (int)(xy & 0xFFFFu);
  r->y = (int)(xy >> 16);
}
