/* GIC-lite: a small interrupt controller in the spirit of the ARM GIC (ours;
 * not register-compatible): 32 inputs, enable, pending, active, an 8-bit
 * priority per input (lower value = more urgent), acknowledge and end of
 * interrupt, one IRQ output to the CPU. A pending, enabled input interrupts
 * when it is more urgent than the running priority (the most urgent active
 * input), so a more urgent interrupt preempts a less urgent handler. */
#ifndef SLAMVP_GIC_REGS_H
#define SLAMVP_GIC_REGS_H

#define GIC_CTRL 0x00u        /* bit 0: deliver interrupts */
#define GIC_ENABLE_SET 0x04u  /* write 1s to enable inputs; read the enable mask */
#define GIC_ENABLE_CLR 0x08u  /* write 1s to disable inputs */
#define GIC_PENDING 0x0Cu     /* read: pending inputs */
#define GIC_ACTIVE 0x10u      /* read: active inputs */
#define GIC_ACK 0x14u         /* read: acknowledge the most urgent deliverable input (1023: none) */
#define GIC_EOI 0x18u         /* write an id: end of that interrupt */
#define GIC_SET_PENDING 0x1Cu /* write 1s: make inputs pending (software-generated interrupts) */
#define GIC_PRIORITY(n) (0x40u + 4u * (n)) /* 8-bit priority of input n */

#define GIC_INPUTS 32u
#define GIC_SPURIOUS 1023u

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). */
#define GIC_REGISTERS(R)                                                                      \
  R(CTRL, GIC_CTRL, 1, 0, RW, 0, 1u, "bit 0: deliver interrupts")                             \
  R(ENABLE_SET, GIC_ENABLE_SET, 1, 0, RW, 0, 0, "write 1s: enable inputs; read: the enabled") \
  R(ENABLE_CLR, GIC_ENABLE_CLR, 1, 0, WO, 0, 0, "write 1s: disable inputs")                   \
  R(PENDING, GIC_PENDING, 1, 0, RO, 0, 0, "pending inputs")                                   \
  R(ACTIVE, GIC_ACTIVE, 1, 0, RO, 0, 0, "active inputs (acknowledged, not ended)")            \
  R(ACK, GIC_ACK, 1, 0, RO, GIC_SPURIOUS, 0,                                                  \
    "read: the most urgent deliverable input, now active (1023: none)")                       \
  R(EOI, GIC_EOI, 1, 0, WO, 0, 0, "write an input: the end of its interrupt")                 \
  R(SET_PENDING, GIC_SET_PENDING, 1, 0, WO, 0, 0, "write 1s: make inputs pending")            \
  R(PRIORITY, GIC_PRIORITY(0), GIC_INPUTS, 4, RW, 0, 0xFFu, "input n's priority (0: most urgent)")

#endif
