/* GIC-lite driver: enable inputs, set priorities, register handlers. */
#ifndef SLAMVP_BSP_GIC_H
#define SLAMVP_BSP_GIC_H

typedef void (*gic_handler)(unsigned id);

void gic_init(void);
void gic_register(unsigned id, gic_handler handler, unsigned priority);
void gic_enable(unsigned id);
void gic_disable(unsigned id);
/* A software-generated interrupt: make input `id` pending. */
void gic_set_pending(unsigned id);
/* CPSR.I: let the CPU take IRQs, or mask them. */
void irq_enable(void);
void irq_disable(void);
/* Wait for an interrupt (WFI). */
void cpu_wait_for_interrupt(void);
/* Sleep in WFI until a handler sets `*flag` (or `max_wakeups` WFIs pass) and
 * return how many WFIs it took. Race-free: the flag is tested with IRQs
 * masked, and WFI wakes on a pending IRQ even while they are. */
unsigned wait_for_interrupt_flag(volatile int* flag, unsigned max_wakeups);
/* The same until `*counter` reaches `target`. */
unsigned wait_for_interrupt_count(volatile int* counter, int target, unsigned max_wakeups);
/* Called by the IRQ vector: acknowledge, run the handler with IRQs unmasked
 * (more urgent interrupts preempt it), end of interrupt. */
void gic_dispatch(void);

#endif
