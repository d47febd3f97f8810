#include "correlator.h"

#include <string.h>

#include "memory_map.h"

#define REG(offset) (*(volatile uint32_t*)(SLAMVP_CORRELATOR_BASE + (offset)))

static uint32_t pack(int x, int y) {
  return (uint32_t)(uint16_t)(int16_t)x | ((uint32_t)(uint16_t)(int16_t)y << 16);
}

int correlator_present(void) {
  return REG(CORR_ID) == CORR_ID_VALUE;
}

unsigned correlator_cores(void) {
  return REG(CORR_CORES);
}

void correlator_load(unsigned slot, const struct correlator_slot* s) {
  for (unsigned k = 0; k < 4; ++k) {
    uint32_t word;
    memcpy(&word, s->descriptor + 4 * k, 4);
    REG(CORR_SLOT(slot) + CORR_SLOT_DESCRIPTOR(k)) = word;
  }
  REG(CORR_SLOT(slot) + CORR_SLOT_TOP_LEFT) = pack(s->x0, s->y0);
  REG(CORR_SLOT(slot) + CORR_SLOT_BOTTOM_RIGHT) = pack(s->x1, s->y1);
  REG(CORR_SLOT(slot) + CORR_SLOT_CONTROL) = s->enabled ? CORR_SLOT_ENABLE : 0u;
}

void correlator_arm(uint32_t irq_enables) {
  REG(CORR_CONTROL) = CORR_CONTROL_ARM | irq_enables;
}

uint32_t correlator_status(void) {
  return REG(CORR_STATUS);
}

uint32_t correlator_irq_status(void) {
  return REG(CORR_IRQ_STATUS);
}

void correlator_clear_irq(uint32_t bits) {
  REG(CORR_IRQ_STATUS) = bits;
}

uint32_t correlator_frame(void) {
  return REG(CORR_FRAME_ID);
}

void correlator_result(unsigned slot, struct correlator_result* r) {
  const uint32_t v = REG(CORR_SLOT(slot) + CORR_SLOT_RESULT);
  const uint32_t xy = REG(CORR_SLOT(slot) + CORR_SLOT_RESULT_XY);
  r->valid = (v & CORR_RESULT_VALID) != 0;
  r->distance = v & 0xFFu;
  r->x = (int)(xy & 0xFFFFu);
  r->y = (int)(xy >> 16);
}
