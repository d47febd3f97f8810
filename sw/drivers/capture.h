/* Capture: what the apps that take the camera's frames through the VDMA and
 * the FAST + BRIEF IP's feature lists through the AXI DMA's S2MM channel
 * share: acknowledging their interrupts and starting them. Inline, so each
 * app's interrupt handler stays one function. */
#ifndef SLAMVP_CAPTURE_H
#define SLAMVP_CAPTURE_H

#include <stdint.h>

#include "axi_dma/regs.h"
#include "dma.h"
#include "fast_brief.h"
#include "vdma.h"
#include "vdma/regs.h"

/* The VDMA's interrupt: clears it, returns the status that raised it
 * (VDMA_SR_FRMCNT_IRQ: a frame is in its buffer). */
static inline uint32_t capture_vdma_interrupt(void) {
  const uint32_t status = vdma_s2mm_status();
  vdma_s2mm_clear(status & (VDMA_SR_FRMCNT_IRQ | VDMA_SR_ERR_IRQ));
  return status;
}

/* The S2MM channel's interrupt: clears it, returns the status that raised it
 * (DMA_SR_IOC_IRQ: a list is in memory; DMA_SR_ERR_IRQ: the channel halted). */
static inline uint32_t capture_list_interrupt(void) {
  const uint32_t status = dma_status(DMA_CHANNEL_S2MM);
  dma_clear(DMA_CHANNEL_S2MM, status & (DMA_SR_IOC_IRQ | DMA_SR_ERR_IRQ));
  return status;
}

/* Defines `handler`, the VDMA's interrupt handler for gic_register: it counts
 * each frame written in `frames` (a volatile int). */
#define CAPTURE_VDMA_HANDLER(handler, frames)                      \
  static void handler(unsigned id) {                               \
    (void)id;                                                      \
    if (capture_vdma_interrupt() & VDMA_SR_FRMCNT_IRQ) ++(frames); \
  }

/* Frames into the ring `frames` describes. */
static inline void capture_start_frames(const struct vdma_s2mm_config* frames) {
  vdma_reset();
  vdma_s2mm_start(frames);
}

/* The IP's lists into memory: the S2MM channel armed for the first at
 * `first_list` (`capacity` records), the IP started with `config` and the
 * interrupt enables `irqs`. A macro: its arguments are read where the
 * channel is armed, after the DMA's reset. */
#define CAPTURE_START_LISTS(first_list, capacity, config, irqs)          \
  do {                                                                   \
    dma_reset();                                                         \
    dma_run(DMA_CHANNEL_S2MM, DMA_CR_IOC_IRQ_EN | DMA_CR_ERR_IRQ_EN, 0); \
    fast_brief_arm((first_list), (capacity));                            \
    fast_brief_start((config), (irqs));                                  \
  } while (0)

#endif
