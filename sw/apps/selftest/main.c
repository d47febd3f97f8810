/* The platform's self-test: float and NEON math, the global timer, a timer
 * interrupt taken from WFI, nested interrupt priorities and a register read
 * back from every peripheral. Each check is a named trace slice; results go
 * to `selftest_results` (results.h) for the host to read back, a line per
 * check to the UART, and the exit code is the number of failed checks. */
#include <arm_neon.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "gic.h"
#include "gic/regs.h"
#include "mmio.h"
#include "results.h"
#include "simctrl/regs.h"
#include "timer.h"
#include "timer/regs.h"
#include "trace.h"
#include "tracemark/regs.h"
#include "uart/regs.h"


#define IRQ_URGENT 1u /* software-generated, priority 0x40 */
#define IRQ_LAZY 2u   /* software-generated, priority 0xC0 */
#define PRIORITY_URGENT 0x40u
#define PRIORITY_TIMER 0x80u
#define PRIORITY_LAZY 0xC0u
#define ONESHOT_TICKS 20000u /* 60 us at PERIPHCLK 333.33 MHz */
#define SPIN_LIMIT 100000u   /* bound on waiting for an interrupt that must come */

struct selftest_results selftest_results;

static const char* const check_names[CHECK_COUNT] = {"float", "neon",   "timer", "timer_irq",
                                                     "wfi",   "nested", "mmio"};

static uint32_t xorshift_state = SELFTEST_SEED;
static uint32_t next_random(void) {
  uint32_t x = xorshift_state;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  return xorshift_state = x;
}

static uint32_t bits_of_float(float f) {
  uint32_t u;
  memcpy(&u, &f, sizeof u);
  return u;
}

static void store_double(uint32_t out[2], double d) {
  uint64_t u;
  memcpy(&u, &d, sizeof u);
  out[0] = (uint32_t)u;
  out[1] = (uint32_t)(u >> 32);
}

/* --- float ---------------------------------------------------------------- */
static int check_float(struct selftest_results* r) {
  volatile double two = 2.0; /* not folded at compile time */
  double x = 1.0;
  for (int i = 0; i < 6; ++i) x = (x + two / x) / 2.0;
  double root;
  __asm__("vsqrt.f64 %P0, %P1" : "=w"(root) : "w"(two));
  store_double(r->newton_sqrt2, x);
  store_double(r->vsqrt2, root);
  const uint64_t a = ((uint64_t)r->newton_sqrt2[1] << 32) | r->newton_sqrt2[0];
  const uint64_t b = ((uint64_t)r->vsqrt2[1] << 32) | r->vsqrt2[0];
  const uint64_t ulps = a > b ? a - b : b - a;
  return ulps <= 1 && root * root > 1.9999999 && root * root < 2.0000001;
}

/* --- NEON ----------------------------------------------------------------- */
static uint32_t popcount_scalar(uint32_t x) {
  x = x - ((x >> 1) & 0x55555555u);
  x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
  x = (x + (x >> 4)) & 0x0F0F0F0Fu;
  return (x * 0x01010101u) >> 24;
}

static uint32_t hamming_neon(const uint32_t* a, const uint32_t* b) {
  uint8x16_t lo = veorq_u8(vld1q_u8((const uint8_t*)a), vld1q_u8((const uint8_t*)b));
  uint8x16_t hi = veorq_u8(vld1q_u8((const uint8_t*)(a + 4)), vld1q_u8((const uint8_t*)(b + 4)));
  uint16x8_t counts = vaddq_u16(vpaddlq_u8(vcntq_u8(lo)), vpaddlq_u8(vcntq_u8(hi)));
  uint64x2_t sums = vpaddlq_u32(vpaddlq_u16(counts));
  return (uint32_t)(vgetq_lane_u64(sums, 0) + vgetq_lane_u64(sums, 1));
}

static int check_neon(struct selftest_results* r) {
  uint32_t da[SELFTEST_PAIRS][SELFTEST_DESCRIPTOR_WORDS],
      db[SELFTEST_PAIRS][SELFTEST_DESCRIPTOR_WORDS];
  for (unsigned p = 0; p < SELFTEST_PAIRS; ++p) {
    for (unsigned w = 0; w < SELFTEST_DESCRIPTOR_WORDS; ++w) da[p][w] = next_random();
    for (unsigned w = 0; w < SELFTEST_DESCRIPTOR_WORDS; ++w) db[p][w] = next_random();
  }
  float va[8][4], vb[8][4];
  for (unsigned k = 0; k < 8; ++k)
    for (unsigned l = 0; l < 4; ++l) va[k][l] = (float)(next_random() >> 8) * (1.0f / 16777216.0f);
  for (unsigned k = 0; k < 8; ++k)
    for (unsigned l = 0; l < 4; ++l) vb[k][l] = (float)(next_random() >> 8) * (1.0f / 16777216.0f);

  int ok = 1;
  for (unsigned p = 0; p < SELFTEST_PAIRS; ++p) {
    uint32_t scalar = 0;
    for (unsigned w = 0; w < SELFTEST_DESCRIPTOR_WORDS; ++w)
      scalar += popcount_scalar(da[p][w] ^ db[p][w]);
    r->hamming_neon[p] = hamming_neon(da[p], db[p]);
    r->hamming_scalar[p] = scalar;
    ok = ok && r->hamming_neon[p] == scalar;
  }
  float32x4_t acc = vdupq_n_f32(0.0f);
  for (unsigned k = 0; k < 8; ++k) acc = vmlaq_f32(acc, vld1q_f32(va[k]), vld1q_f32(vb[k]));
  float out[4];
  vst1q_f32(out, acc);
  for (unsigned l = 0; l < 4; ++l) {
    r->mla_f32[l] = bits_of_float(out[l]);
    ok = ok && out[l] > 0.0f && out[l] < 8.0f;
  }
  return ok;
}

/* --- interrupts ------------------------------------------------------------ */
enum { PHASE_ONESHOT, PHASE_NESTED };
static volatile int phase;
static volatile int oneshot_taken;
static volatile uint64_t oneshot_entry, oneshot_compare;
static volatile unsigned log_length;
static volatile int urgent_done, lazy_done;

static void log_event(char c) {
  if (log_length + 1 < sizeof selftest_results.nested_log) {
    selftest_results.nested_log[log_length] = c;
    log_length = log_length + 1;
  }
}

static void on_timer(unsigned id) {
  (void)id;
  const uint64_t now = timer_now();
  timer_stop_irq();
  timer_clear_event();
  if (phase == PHASE_ONESHOT) {
    oneshot_entry = now;
    oneshot_compare = timer_comparator();
    oneshot_taken = 1;
    return;
  }
  /* Nested: a less urgent interrupt must wait, a more urgent one preempts. */
  log_event('<');
  gic_set_pending(IRQ_LAZY);
  for (volatile unsigned i = 0; i < 1000u && !lazy_done; ++i) {
  }
  log_event('.');
  gic_set_pending(IRQ_URGENT);
  unsigned spins = 0;
  for (; spins < SPIN_LIMIT && !urgent_done; ++spins) {
  }
  selftest_results.urgent_spins = spins;
  log_event('>');
}

static void on_urgent(unsigned id) {
  (void)id;
  log_event('U');
  urgent_done = 1;
}

static void on_lazy(unsigned id) {
  (void)id;
  log_event('L');
  lazy_done = 1;
}

static int check_timer(struct selftest_results* r, uint64_t before, uint64_t after) {
  r->timer_ticks = (uint32_t)(after - before);
  return after > before && (after >> 32) == (before >> 32) + ((uint32_t)after < (uint32_t)before);
}

static int check_timer_irq_and_wfi(struct selftest_results* r, int* wfi_ok) {
  phase = PHASE_ONESHOT;
  const uint64_t start = timer_now();
  timer_oneshot_irq(ONESHOT_TICKS);
  const unsigned wakeups = wait_for_interrupt_flag(&oneshot_taken, SPIN_LIMIT);
  r->wfi_wakeups = wakeups;
  if (!oneshot_taken) {
    *wfi_ok = 0;
    return 0;
  }
  r->irq_latency_ticks = (uint32_t)(oneshot_entry - oneshot_compare);
  /* The CPU slept until the comparator: at least the programmed delay passed. */
  *wfi_ok = wakeups >= 1 && oneshot_entry - start >= ONESHOT_TICKS;
  return oneshot_entry >= oneshot_compare && oneshot_compare >= start + ONESHOT_TICKS;
}

static int check_nested(struct selftest_results* r) {
  phase = PHASE_NESTED;
  timer_oneshot_irq(1000);
  wait_for_interrupt_flag(&lazy_done, SPIN_LIMIT);
  return strcmp(r->nested_log, "<.U>L") == 0;
}

/* --- MMIO ------------------------------------------------------------------ */
static int check_mmio(struct selftest_results* r) {
  r->simctrl_id = MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_ID);
  r->uart_cr = MMIO32(SLAMVP_UART1_BASE, UART_CR);
  MMIO32(SLAMVP_GIC_BASE, GIC_PRIORITY(5)) = 0xA5u;
  r->gic_priority = MMIO32(SLAMVP_GIC_BASE, GIC_PRIORITY(5));
  trace_begin(100, "mmio-open");
  r->tracemark_open = MMIO32(SLAMVP_TRACEMARK_BASE, TRACEMARK_OPEN);
  trace_end(100);
  timer_stop_irq(); /* the comparator is off: a new value cannot fire */
  MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COMPARE_LO) = 0x12345678u;
  r->timer_compare_lo = MMIO32(SLAMVP_GTIMER_BASE, GTIMER_COMPARE_LO);
  return r->simctrl_id == SIMCTRL_ID_VALUE && (r->uart_cr & UART_CR_TXEN) &&
         r->gic_priority == 0xA5u && r->tracemark_open == 2u && r->timer_compare_lo == 0x12345678u;
}

static void report(struct selftest_results* r, unsigned check, int passed) {
  trace_end(check);
  if (passed) r->passed |= 1u << check;
  printf("selftest: %s %s\n", check_names[check], passed ? "passed" : "FAILED");
}

int main(void) {
  struct selftest_results* r = &selftest_results;
  r->checks = CHECK_COUNT;
  gic_init();
  gic_register(SLAMVP_IRQ_GTIMER, on_timer, PRIORITY_TIMER);
  gic_register(IRQ_URGENT, on_urgent, PRIORITY_URGENT);
  gic_register(IRQ_LAZY, on_lazy, PRIORITY_LAZY);
  gic_enable(SLAMVP_IRQ_GTIMER);
  gic_enable(IRQ_URGENT);
  gic_enable(IRQ_LAZY);
  timer_start();
  irq_enable();

  trace_begin(CHECK_FLOAT, check_names[CHECK_FLOAT]);
  report(r, CHECK_FLOAT, check_float(r));

  trace_begin(CHECK_TIMER, check_names[CHECK_TIMER]);
  trace_begin(CHECK_NEON, check_names[CHECK_NEON]);
  const uint64_t before = timer_now();
  const int neon_ok = check_neon(r);
  const uint64_t after = timer_now();
  report(r, CHECK_NEON, neon_ok);
  report(r, CHECK_TIMER, check_timer(r, before, after));

  trace_begin(CHECK_WFI, check_names[CHECK_WFI]);
  trace_begin(CHECK_TIMER_IRQ, check_names[CHECK_TIMER_IRQ]);
  int wfi_ok = 0;
  const int irq_ok = check_timer_irq_and_wfi(r, &wfi_ok);
  report(r, CHECK_TIMER_IRQ, irq_ok);
  report(r, CHECK_WFI, wfi_ok);

  trace_begin(CHECK_NESTED, check_names[CHECK_NESTED]);
  report(r, CHECK_NESTED, check_nested(r));

  trace_begin(CHECK_MMIO, check_names[CHECK_MMIO]);
  report(r, CHECK_MMIO, check_mmio(r));
  irq_disable();

  unsigned passed = 0;
  for (unsigned c = 0; c < CHECK_COUNT; ++c) passed += (r->passed >> c) & 1u;
  r->magic = SELFTEST_MAGIC;
  printf("selftest: %u/%u checks passed\n", passed, (unsigned)CHECK_COUNT);
  return (int)(CHECK_COUNT - passed);
}
