/* What dma_test leaves in memory (symbol `dma_test_results`): one word per
 * check, 1 when it passed, and the figures the host test looks at. */
#ifndef DMA_TEST_RESULTS_H
#define DMA_TEST_RESULTS_H

#include <stdint.h>

#define DMA_TEST_BYTES 4096u
#define DMA_TEST_DESCRIPTORS 4u

struct dma_test_results {
  uint32_t scatter_gather;       /* SR.SGIncld */
  uint32_t halted_after_reset;   /* both channels Halted, not Idle */
  uint32_t idle_when_running;    /* RS set: Halted clear, Idle set */
  uint32_t busy_while_moving;    /* Idle clear once a transfer starts */
  uint32_t ioc_interrupts;       /* IOC interrupts taken (MM2S + S2MM) */
  uint32_t data_matches;         /* the destination equals the source */
  uint32_t s2mm_bytes;           /* bytes received (LENGTH or descriptor status) */
  uint32_t descriptors_complete; /* SG: descriptors with Cmplt (both channels) */
  uint32_t eof_on_last;          /* SG: RXEOF on the last S2MM descriptor only */
  uint32_t ioc_cleared;          /* IOC_Irq write-1-to-clear */
  uint32_t decode_error;         /* a bad address: DMADecErr, Err_Irq, Halted */
  uint32_t error_interrupts;
  uint32_t internal_error;   /* a zero length: DMAIntErr */
  uint32_t reset_clears;     /* after a reset: Halted, no error bits */
  uint32_t delay_interrupts; /* SG: two descriptors below a threshold of 4, IRQDelay 1: one per
                                channel */
  uint32_t passed;           /* all of the above */
};

#endif
