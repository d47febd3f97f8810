/* Global timer: the Cortex-A9 MPCore's 64-bit global timer (ARM DDI 0407,
 * 4.3), at the Zynq's 0xF8F00200, clocked by PERIPHCLK = CPU clock / 2. */
#ifndef SLAMVP_TIMER_REGS_H
#define SLAMVP_TIMER_REGS_H

#define GTIMER_COUNTER_LO 0x00u
#define GTIMER_COUNTER_HI 0x04u
#define GTIMER_CONTROL \
  0x08u /* bit 0 enable, 1 comparator enable, 2 IRQ enable, 3 auto-increment, 15:8 prescaler */
#define GTIMER_STATUS 0x0Cu /* bit 0 event flag; write 1 to clear */
#define GTIMER_COMPARE_LO 0x10u
#define GTIMER_COMPARE_HI 0x14u
#define GTIMER_AUTO_INC 0x18u

#define GTIMER_CONTROL_ENABLE (1u << 0)
#define GTIMER_CONTROL_COMP_ENABLE (1u << 1)
#define GTIMER_CONTROL_IRQ_ENABLE (1u << 2)
#define GTIMER_CONTROL_AUTO_INC (1u << 3)

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). */
#define GTIMER_REGISTERS(R)                                                               \
  R(COUNTER_LO, GTIMER_COUNTER_LO, 1, 0, RW, 0, 0xFFFFFFFFu, "counter, bits 31:0")        \
  R(COUNTER_HI, GTIMER_COUNTER_HI, 1, 0, RW, 0, 0xFFFFFFFFu, "counter, bits 63:32")       \
  R(CONTROL, GTIMER_CONTROL, 1, 0, RW, 0, 0xFFFFFFFFu,                                    \
    "enable, comparator enable, IRQ enable, auto-increment, prescaler 15:8")              \
  R(STATUS, GTIMER_STATUS, 1, 0, W1C, 0, 1u, "bit 0: the counter reached the comparator") \
  R(COMPARE_LO, GTIMER_COMPARE_LO, 1, 0, RW, 0, 0xFFFFFFFFu, "comparator, bits 31:0")     \
  R(COMPARE_HI, GTIMER_COMPARE_HI, 1, 0, RW, 0, 0xFFFFFFFFu, "comparator, bits 63:32")    \
  R(AUTO_INC, GTIMER_AUTO_INC, 1, 0, RW, 0, 0xFFFFFFFFu, "added to the comparator at a match")

#endif
