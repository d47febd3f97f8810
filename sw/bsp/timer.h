/* The Cortex-A9 global timer: a 64-bit counter at PERIPHCLK (CPU clock / 2). */
#ifndef SLAMVP_BSP_TIMER_H
#define SLAMVP_BSP_TIMER_H

#include <stdint.h>

void timer_start(void);
uint64_t timer_now(void);
/* Periodic comparator interrupt every `period` ticks, the first at now + period. */
void timer_periodic_irq(uint64_t period);
/* One comparator interrupt at now + delay ticks. */
void timer_oneshot_irq(uint64_t delay);
void timer_stop_irq(void);
void timer_clear_event(void);
uint64_t timer_comparator(void);

#endif
