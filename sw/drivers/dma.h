/* AXI DMA driver: simple-mode transfers and scatter-gather descriptor chains
 * on the MM2S and S2MM channels. Registers: vp/periph/axi_dma/regs.h. */
#ifndef SLAMVP_DRIVER_DMA_H
#define SLAMVP_DRIVER_DMA_H

#include <stdint.h>

#include "axi_dma/regs.h"

enum dma_channel { DMA_CHANNEL_MM2S = DMA_MM2S, DMA_CHANNEL_S2MM = DMA_S2MM };

/* A scatter-gather descriptor as the hardware reads it (64-byte aligned). */
struct dma_descriptor {
  uint32_t next, next_msb, buffer, buffer_msb, reserved[2], control, status, app[5];
  uint32_t pad[3];
} __attribute__((aligned(64)));

void dma_reset(void);
int dma_has_scatter_gather(void);
uint32_t dma_status(enum dma_channel ch);
void dma_clear(enum dma_channel ch, uint32_t bits); /* write 1 to clear interrupt bits */
/* Sets RS with the given interrupt enables (DMA_CR_*_IRQ_EN) and, for
 * scatter-gather, the completions per IOC interrupt. */
void dma_run(enum dma_channel ch, uint32_t irq_enables, unsigned irq_threshold);
void dma_halt(enum dma_channel ch);
/* Simple mode: one buffer; writing the length starts it. */
void dma_simple(enum dma_channel ch, uint32_t address, uint32_t length);
uint32_t dma_simple_length(enum dma_channel ch); /* S2MM: bytes received */
/* Scatter-gather: links `count` descriptors into a chain over `buffers`
 * (`length` bytes each); MM2S marks the first SOF and the last EOF. */
void dma_chain(struct dma_descriptor* d, unsigned count, const uint32_t* buffers, uint32_t length,
               int mm2s);
/* Sets CURDESC (halted), runs, then TAILDESC starts the chain. */
void dma_start_chain(enum dma_channel ch, struct dma_descriptor* first, struct dma_descriptor* last,
                     uint32_t irq_enables, unsigned irq_threshold);

#endif
