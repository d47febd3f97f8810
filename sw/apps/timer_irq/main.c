/* Periodic global-timer interrupts taken while the CPU waits in WFI: the
 * firmware measures, in timer ticks, each interrupt's latency (handler entry
 * minus the comparator value that fired) and the period between entries. */
#include <stdint.h>
#include <stdio.h>

#include "gic.h"
#include "timer.h"
#include "memory_map.h"
#include "timer/regs.h"

#define PERIOD 33333u /* ticks of PERIPHCLK: 100 us at 333.33 MHz */
#define COUNT 10

static volatile unsigned taken;
static volatile uint64_t entry[COUNT], fired[COUNT];

static void on_timer(unsigned id) {
  (void)id;
  const uint64_t now = timer_now();
  timer_clear_event();
  if (taken < COUNT) {
    /* Auto-increment has already moved the comparator one period on. */
    fired[taken] = timer_comparator() - PERIOD;
    entry[taken] = now;
  }
  ++taken;
}

int main(void) {
  gic_init();
  gic_register(SLAMVP_IRQ_GTIMER, on_timer, 0x80);
  gic_enable(SLAMVP_IRQ_GTIMER);
  timer_start();
  timer_periodic_irq(PERIOD);
  irq_enable();
  while (taken < COUNT) cpu_wait_for_interrupt();
  timer_stop_irq();
  irq_disable();
  uint64_t max_latency = 0, min_period = UINT64_MAX, max_period = 0;
  for (unsigned i = 0; i < COUNT; ++i) {
    const uint64_t latency = entry[i] - fired[i];
    if (latency > max_latency) max_latency = latency;
    if (i > 0) {
      const uint64_t period = entry[i] - entry[i - 1];
      if (period < min_period) min_period = period;
      if (period > max_period) max_period = period;
    }
  }
  printf(
      "timer_irq: irqs=%u period_ticks=%u max_latency_ticks=%lu min_period_ticks=%lu "
      "max_period_ticks=%lu\n",
      (unsigned)COUNT, PERIOD, (unsigned long)max_latency, (unsigned long)min_period,
      (unsigned long)max_period);
  return 0;
}
