/* What the selftest leaves in memory (symbol `selftest_results`), read back
 * by the platform's tests after the run (software.dump_symbols). All fields
 * are little-endian 32-bit words; the layout is part of the test contract. */
#ifndef SELFTEST_RESULTS_H
#define SELFTEST_RESULTS_H

#include <stdint.h>

#define SELFTEST_MAGIC 0x53454C46u  /* "SELF": every check ran */
#define SELFTEST_PAIRS 8            /* descriptor pairs for the Hamming check */
#define SELFTEST_DESCRIPTOR_WORDS 8 /* 256-bit descriptors */
#define SELFTEST_SEED 0x2545F491u   /* xorshift32 seed of the descriptors and vectors */

enum selftest_check {
  CHECK_FLOAT, /* double Newton iteration and VSQRT */
  CHECK_NEON,  /* float32x4 multiply-accumulate, VCNT Hamming distances */
  CHECK_TIMER, /* 64-bit global timer counts up */
  CHECK_TIMER_IRQ,
  CHECK_WFI,
  CHECK_NESTED, /* priorities: urgent preempts, lazy waits */
  CHECK_MMIO,   /* a register read back from every peripheral */
  CHECK_COUNT
};

struct selftest_results {
  uint32_t magic;
  uint32_t checks;          /* CHECK_COUNT */
  uint32_t passed;          /* bit per check */
  uint32_t newton_sqrt2[2]; /* double: 6 Newton steps x = (x + 2/x) / 2 from 1.0; lo, hi word */
  uint32_t vsqrt2[2];       /* double: VSQRT.F64 of 2.0 */
  uint32_t mla_f32[4];      /* float32x4: acc = 0; acc += a[k] * b[k] for k = 0..7 (VMLA) */
  uint32_t hamming_neon[SELFTEST_PAIRS];
  uint32_t hamming_scalar[SELFTEST_PAIRS];
  uint32_t timer_ticks;       /* global timer ticks across the NEON check */
  uint32_t irq_latency_ticks; /* one-shot comparator to handler entry */
  uint32_t wfi_wakeups;       /* WFIs before the one-shot interrupt was taken */
  char nested_log[8];         /* handler events in order, NUL-terminated */
  uint32_t simctrl_id;
  uint32_t uart_cr;
  uint32_t gic_priority;     /* PRIORITY(5) after writing 0xA5 */
  uint32_t tracemark_open;   /* OPEN inside one slice */
  uint32_t timer_compare_lo; /* COMPARE_LO after writing 0x12345678 */
  uint32_t urgent_spins;     /* busy-wait rounds between pending the urgent SGI and its
                                handler: 0, it preempts the next instruction */
};

#endif
