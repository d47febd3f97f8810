#include "gic.h"

#include <stdint.h>

#include "gic/regs.h"
#include "mmio.h"


static gic_handler handlers[GIC_INPUTS];

void gic_init(void) {
  MMIO32(SLAMVP_GIC_BASE, GIC_CTRL) = 1;
}

void gic_register(unsigned id, gic_handler handler, unsigned priority) {
  if (id >= GIC_INPUTS) return;
  handlers[id] = handler;
  MMIO32(SLAMVP_GIC_BASE, GIC_PRIORITY(id)) = priority & 0xFF;
}

void gic_enable(unsigned id) {
  MMIO32(SLAMVP_GIC_BASE, GIC_ENABLE_SET) = 1u << id;
}
void gic_disable(unsigned id) {
  MMIO32(SLAMVP_GIC_BASE, GIC_ENABLE_CLR) = 1u << id;
}

void irq_enable(void) {
  __asm__ volatile("cpsie i" ::: "memory");
}
void irq_disable(void) {
  __asm__ volatile("cpsid i" ::: "memory");
}
void cpu_wait_for_interrupt(void) {
  __asm__ volatile("wfi" ::: "memory");
}

unsigned wait_for_interrupt_flag(volatile int* flag, unsigned max_wakeups) {
  return wait_for_interrupt_count(flag, 1, max_wakeups);
}

unsigned wait_for_interrupt_count(volatile int* counter, int target, unsigned max_wakeups) {
  unsigned wakeups = 0;
  irq_disable();
  while (*counter < target && wakeups < max_wakeups) {
    cpu_wait_for_interrupt();
    ++wakeups;
    /* Take the interrupt that woke us: the ISB ends the instruction stream
     * here so the CPU sees it before IRQs are masked again. */
    __asm__ volatile("cpsie i\n\tisb\n\tcpsid i" ::: "memory");
  }
  irq_enable();
  return wakeups;
}

void gic_set_pending(unsigned id) {
  MMIO32(SLAMVP_GIC_BASE, GIC_SET_PENDING) = 1u << id;
}

void gic_dispatch(void) {
  const uint32_t id = MMIO32(SLAMVP_GIC_BASE, GIC_ACK);
  if (id >= GIC_INPUTS) return; /* spurious */
  /* The GIC now signals only inputs more urgent than this one: let them in. */
  irq_enable();
  if (handlers[id]) handlers[id](id);
  irq_disable();
  MMIO32(SLAMVP_GIC_BASE, GIC_EOI) = id;
}
