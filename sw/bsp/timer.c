#include "timer.h"

#include "memory_map.h"
#include "timer/regs.h"

#define REG(offset) (*(volatile uint32_t*)(SLAMVP_GTIMER_BASE + (offset)))

void timer_start(void) {
  REG(GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE;
}

uint64_t timer_now(void) {
  /* The architecture's read sequence: high, low, high again until stable. */
  uint32_t hi, lo, again;
  do {
    hi = REG(GTIMER_COUNTER_HI);
    lo = REG(GTIMER_COUNTER_LO);
    again = REG(GTIMER_COUNTER_HI);
  } while (hi != again);
  return ((uint64_t)hi << 32) | lo;
}

uint64_t timer_comparator(void) {
  return ((uint64_t)REG(GTIMER_COMPARE_HI) << 32) | REG(GTIMER_COMPARE_LO);
}

void timer_periodic_irq(uint64_t period) {
  REG(GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE; /* comparator off while it is set */
  const uint64_t first = timer_now() + period;
  REG(GTIMER_COMPARE_LO) = (uint32_t)first;
  REG(GTIMER_COMPARE_HI) = (uint32_t)(first >> 32);
  REG(GTIMER_AUTO_INC) = (uint32_t)period;
  REG(GTIMER_STATUS) = 1;
  REG(GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE | GTIMER_CONTROL_COMP_ENABLE |
                        GTIMER_CONTROL_IRQ_ENABLE | GTIMER_CONTROL_AUTO_INC;
}

void timer_oneshot_irq(uint64_t delay) {
  REG(GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE;
  const uint64_t at = timer_now() + delay;
  REG(GTIMER_COMPARE_LO) = (uint32_t)at;
  REG(GTIMER_COMPARE_HI) = (uint32_t)(at >> 32);
  REG(GTIMER_STATUS) = 1;
  REG(GTIMER_CONTROL) =
      GTIMER_CONTROL_ENABLE | GTIMER_CONTROL_COMP_ENABLE | GTIMER_CONTROL_IRQ_ENABLE;
}

void timer_stop_irq(void) {
  REG(GTIMER_CONTROL) = GTIMER_CONTROL_ENABLE;
}
void timer_clear_event(void) {
  REG(GTIMER_STATUS) = 1;
}
