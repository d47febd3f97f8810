#include "timer.h"

#include "mmio.h"
#include "timer/regs.h"


void timer_start(void) {
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE;
}

uint64_t timer_now(void) {
  /* The architecture's read sequence: high, low, high again until stable. */
  uint32_t hi, lo, again;
  do {
    hi = MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COUNTER_HI);
    lo = MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COUNTER_LO);
    again = MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COUNTER_HI);
  } while (hi != again);
  return ((uint64_t)hi << 32) | lo;
}

uint64_t timer_comparator(void) {
  return ((uint64_t)MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COMPARE_HI) << 32) | MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COMPARE_LO);
}

void timer_periodic_irq(uint64_t period) {
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE; /* comparator off while it is set */
  const uint64_t first = timer_now() + period;
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COMPARE_LO) = (uint32_t)first;
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COMPARE_HI) = (uint32_t)(first >> 32);
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_AUTO_INC) = (uint32_t)period;
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_STATUS) = 1;
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE | GTIMER_CONTROL_COMP_ENABLE |
                        GTIMER_CONTROL_IRQ_ENABLE | GTIMER_CONTROL_AUTO_INC;
}

void timer_oneshot_irq(uint64_t delay) {
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE;
  const uint64_t at = timer_now() + delay;
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COMPARE_LO) = (uint32_t)at;
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COMPARE_HI) = (uint32_t)(at >> 32);
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_STATUS) = 1;
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_CONTROL) =
      GTIMER_CONTROL_ENABLE | GTIMER_CONTROL_COMP_ENABLE | GTIMER_CONTROL_IRQ_ENABLE;
}

void timer_stop_irq(void) {
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE;
}
void timer_clear_event(void) {
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_STATUS) = 1;
}
