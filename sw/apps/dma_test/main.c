/* The AXI DMA from firmware, as the Linux driver drives it: reset and run
 * (Halted, Idle), a memory -> stream -> memory loopback of 4 KiB (one simple
 * transfer, or four 1 KiB descriptors per channel with scatter-gather), IOC
 * interrupts, then a bad source address (DMADecErr, error interrupt, Halted)
 * and a zero length (DMAIntErr), each recovered by a reset. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "dma.h"
#include "gic.h"
#include "memory_map.h"
#include "needs.h"
#include "results.h"
#include "trace.h"

SLAMVP_NEEDS("dma");

#define SOURCE 0x09000000u
#define DESTINATION 0x09100000u
#define NOWHERE 0x30000000u /* no memory there: DECERR */

struct dma_test_results dma_test_results;
static struct dma_descriptor mm2s_chain[DMA_TEST_DESCRIPTORS], s2mm_chain[DMA_TEST_DESCRIPTORS];
static volatile int ioc_count, err_count, delay_count;

static void on_dma(unsigned id) {
  const enum dma_channel ch = id == SLAMVP_IRQ_AXI_DMA ? DMA_CHANNEL_MM2S : DMA_CHANNEL_S2MM;
  const uint32_t sr = dma_status(ch);
  if (sr & DMA_SR_IOC_IRQ) ++ioc_count;
  if (sr & DMA_SR_ERR_IRQ) ++err_count;
  if (sr & DMA_SR_DLY_IRQ) ++delay_count;
  dma_clear(ch, sr & (DMA_SR_IOC_IRQ | DMA_SR_DLY_IRQ | DMA_SR_ERR_IRQ));
}

static int both(uint32_t mask, uint32_t value) {
  return (dma_status(DMA_CHANNEL_MM2S) & mask) == value &&
         (dma_status(DMA_CHANNEL_S2MM) & mask) == value;
}

static void wait_for(volatile int* counter, int target) {
  wait_for_interrupt_count(counter, target, 1000000u);
}

int main(void) {
  struct dma_test_results* r = &dma_test_results;
  const uint32_t enables = DMA_CR_IOC_IRQ_EN | DMA_CR_ERR_IRQ_EN;
  gic_init();
  gic_register(SLAMVP_IRQ_AXI_DMA, on_dma, 0x80);
  gic_register(SLAMVP_IRQ_AXI_DMA_2, on_dma, 0x80);
  gic_enable(SLAMVP_IRQ_AXI_DMA);
  gic_enable(SLAMVP_IRQ_AXI_DMA_2);
  irq_enable();

  uint8_t* src = (uint8_t*)SOURCE;
  uint8_t* dst = (uint8_t*)DESTINATION;
  for (unsigned i = 0; i < DMA_TEST_BYTES; ++i) src[i] = (uint8_t)(i * 7 + (i >> 8));
  memset(dst, 0, DMA_TEST_BYTES);

  dma_reset();
  r->scatter_gather = dma_has_scatter_gather();
  r->halted_after_reset = both(DMA_SR_HALTED | DMA_SR_IDLE, DMA_SR_HALTED);

  trace_begin(1, "loopback");
  if (!r->scatter_gather) {
    dma_run(DMA_CHANNEL_S2MM, enables, 1);
    dma_run(DMA_CHANNEL_MM2S, enables, 1);
    r->idle_when_running = both(DMA_SR_HALTED | DMA_SR_IDLE, DMA_SR_IDLE);
    dma_simple(DMA_CHANNEL_S2MM, DESTINATION, DMA_TEST_BYTES * 2); /* room for more */
    dma_simple(DMA_CHANNEL_MM2S, SOURCE, DMA_TEST_BYTES);
    r->busy_while_moving = both(DMA_SR_IDLE, 0);
    wait_for(&ioc_count, 2);
    r->s2mm_bytes = dma_simple_length(DMA_CHANNEL_S2MM);
    r->descriptors_complete = 0;
    r->eof_on_last = 1;
  } else {
    uint32_t src_buffers[DMA_TEST_DESCRIPTORS], dst_buffers[DMA_TEST_DESCRIPTORS];
    const uint32_t piece = DMA_TEST_BYTES / DMA_TEST_DESCRIPTORS;
    for (unsigned i = 0; i < DMA_TEST_DESCRIPTORS; ++i) {
      src_buffers[i] = SOURCE + i * piece;
      dst_buffers[i] = DESTINATION + i * piece;
    }
    dma_chain(mm2s_chain, DMA_TEST_DESCRIPTORS, src_buffers, piece, 1);
    dma_chain(s2mm_chain, DMA_TEST_DESCRIPTORS, dst_buffers, piece, 0);
    /* One IOC interrupt per channel for the whole chain. */
    dma_start_chain(DMA_CHANNEL_S2MM, &s2mm_chain[0], &s2mm_chain[DMA_TEST_DESCRIPTORS - 1],
                    enables, DMA_TEST_DESCRIPTORS);
    r->busy_while_moving = (dma_status(DMA_CHANNEL_S2MM) & DMA_SR_IDLE) == 0;
    dma_start_chain(DMA_CHANNEL_MM2S, &mm2s_chain[0], &mm2s_chain[DMA_TEST_DESCRIPTORS - 1],
                    enables, DMA_TEST_DESCRIPTORS);
    wait_for(&ioc_count, 2);
    r->idle_when_running = both(DMA_SR_HALTED | DMA_SR_IDLE, DMA_SR_IDLE);
    unsigned complete = 0, eof = 0;
    r->s2mm_bytes = 0;
    for (unsigned i = 0; i < DMA_TEST_DESCRIPTORS; ++i) {
      complete += (mm2s_chain[i].status & DMA_BD_STATUS_CMPLT) != 0;
      complete += (s2mm_chain[i].status & DMA_BD_STATUS_CMPLT) != 0;
      r->s2mm_bytes += s2mm_chain[i].status & DMA_LENGTH_MASK;
      eof |= ((s2mm_chain[i].status & DMA_BD_STATUS_EOF) != 0) << i;
    }
    r->descriptors_complete = complete;
    r->eof_on_last = eof == 1u << (DMA_TEST_DESCRIPTORS - 1);
  }
  trace_end(1);
  r->ioc_interrupts = (uint32_t)ioc_count;
  r->data_matches = memcmp(src, dst, DMA_TEST_BYTES) == 0;
  r->ioc_cleared = both(DMA_SR_IOC_IRQ, 0); /* the handler cleared them */

  if (r->scatter_gather) {
    /* Fewer completions than the threshold: the delay timer interrupts (IRQDelay 1: 125 clocks). */
    dma_reset();
    const uint32_t piece = DMA_TEST_BYTES / DMA_TEST_DESCRIPTORS;
    const uint32_t srcs[2] = {SOURCE, SOURCE + piece}, dsts[2] = {DESTINATION, DESTINATION + piece};
    dma_chain(mm2s_chain, 2, srcs, piece, 1);
    dma_chain(s2mm_chain, 2, dsts, piece, 0);
    const uint32_t delay = DMA_CR_DLY_IRQ_EN | DMA_CR_IOC_IRQ_EN | (1u << DMA_CR_IRQ_DELAY_SHIFT);
    dma_start_chain(DMA_CHANNEL_S2MM, &s2mm_chain[0], &s2mm_chain[1], delay, 4);
    dma_start_chain(DMA_CHANNEL_MM2S, &mm2s_chain[0], &mm2s_chain[1], delay, 4);
    wait_for(&delay_count, 2);
    r->delay_interrupts = (uint32_t)delay_count;
  }

  /* A source nothing decodes: DMADecErr, an error interrupt, the channel halts. */
  trace_begin(2, "errors");
  dma_reset();
  if (!r->scatter_gather) {
    dma_run(DMA_CHANNEL_MM2S, enables, 1);
    dma_simple(DMA_CHANNEL_MM2S, NOWHERE, 256);
  } else {
    const uint32_t nowhere = NOWHERE;
    dma_chain(mm2s_chain, 1, &nowhere, 256, 1);
    dma_start_chain(DMA_CHANNEL_MM2S, &mm2s_chain[0], &mm2s_chain[0], enables, 1);
  }
  wait_for(&err_count, 1);
  const uint32_t sr = dma_status(DMA_CHANNEL_MM2S);
  r->decode_error = (sr & DMA_SR_DEC_ERR) && (sr & DMA_SR_HALTED);
  r->error_interrupts = (uint32_t)err_count;
  /* A zero length: DMAIntErr. */
  dma_reset();
  if (!r->scatter_gather) {
    dma_run(DMA_CHANNEL_MM2S, 0, 1);
    dma_simple(DMA_CHANNEL_MM2S, SOURCE, 0);
  } else {
    const uint32_t source = SOURCE;
    dma_chain(mm2s_chain, 1, &source, 0, 1);
    dma_start_chain(DMA_CHANNEL_MM2S, &mm2s_chain[0], &mm2s_chain[0], 0, 1);
  }
  for (unsigned spins = 0; !(dma_status(DMA_CHANNEL_MM2S) & DMA_SR_HALTED) && spins < 100000u;
       ++spins) {
  }
  r->internal_error = (dma_status(DMA_CHANNEL_MM2S) & DMA_SR_INT_ERR) != 0;
  dma_reset();
  r->reset_clears = both(DMA_SR_HALTED | 0x7FF0u, DMA_SR_HALTED);
  trace_end(2);

  r->passed = r->halted_after_reset && r->idle_when_running && r->busy_while_moving &&
              r->ioc_interrupts == 2 && r->data_matches && r->s2mm_bytes == DMA_TEST_BYTES &&
              r->descriptors_complete == (r->scatter_gather ? 2 * DMA_TEST_DESCRIPTORS : 0) &&
              r->eof_on_last && r->ioc_cleared && r->decode_error && r->error_interrupts == 1 &&
              r->internal_error && r->reset_clears &&
              r->delay_interrupts == (r->scatter_gather ? 2u : 0u);
  printf(
      "dma_test: %s mode: halted/idle %u/%u/%u ioc=%u data=%s bytes=%u descriptors=%u eof=%u "
      "decerr=%u errirq=%u interr=%u reset=%u: %s\n",
      r->scatter_gather ? "scatter-gather" : "simple", (unsigned)r->halted_after_reset,
      (unsigned)r->idle_when_running, (unsigned)r->busy_while_moving, (unsigned)r->ioc_interrupts,
      r->data_matches ? "ok" : "WRONG", (unsigned)r->s2mm_bytes, (unsigned)r->descriptors_complete,
      (unsigned)r->eof_on_last, (unsigned)r->decode_error, (unsigned)r->error_interrupts,
      (unsigned)r->internal_error, (unsigned)r->reset_clears, r->passed ? "passed" : "FAILED");
  return r->passed ? 0 : 1;
}
