/* GIC-lite driver: enable inputs, set priorities, register handlers. */
#ifndef SLAMVP_BSP_GIC_H
#define SLAMVP_BSP_GIC_H

typedef void (*gic_handler)(unsigned id);

void gic_init(void);
void gic_register(unsigned id, gic_handler handler, unsigned priority);
void gic_enable(unsigned id);
void gic_disable(unsigned id);
/* CPSR.I: let the CPU take IRQs, or mask them. */
void irq_enable(void);
void irq_disable(void);
/* Wait for an interrupt (WFI). */
void cpu_wait_for_interrupt(void);
/* Called by the IRQ vector: acknowledge, run the handler, end of interrupt. */
void gic_dispatch(void);

#endif
