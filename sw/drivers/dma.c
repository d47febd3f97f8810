#include "dma.h"

#include "mmio.h"


void dma_reset(void) {
  MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(DMA_MM2S), DMA_CR) = DMA_CR_RESET; /* resets both channels */
}

int dma_has_scatter_gather(void) {
  return (MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(DMA_MM2S), DMA_SR) & DMA_SR_SG_INCLD) != 0;
}

uint32_t dma_status(enum dma_channel ch) {
  return MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_SR);
}

void dma_clear(enum dma_channel ch, uint32_t bits) {
  MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_SR) = bits;
}

void dma_run(enum dma_channel ch, uint32_t irq_enables, unsigned irq_threshold) {
  MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_CR) =
      DMA_CR_RS | irq_enables | ((irq_threshold & 0xFFu) << DMA_CR_IRQ_THRESHOLD_SHIFT);
}

void dma_halt(enum dma_channel ch) {
  MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_CR) = MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_CR) & ~DMA_CR_RS;
}

void dma_simple(enum dma_channel ch, uint32_t address, uint32_t length) {
  MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_ADDR) = address;
  MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_LENGTH) = length;
}

uint32_t dma_simple_length(enum dma_channel ch) {
  return MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_LENGTH);
}

void dma_chain(struct dma_descriptor* d, unsigned count, const uint32_t* buffers, uint32_t length,
               int mm2s) {
  for (unsigned i = 0; i < count; ++i) {
    d[i] = (struct dma_descriptor){0};
    d[i].next = (uint32_t)(uintptr_t)&d[(i + 1) % count];
    d[i].buffer = buffers[i];
    d[i].control = length & DMA_LENGTH_MASK;
    if (mm2s && i == 0) d[i].control |= DMA_BD_CONTROL_SOF;
    if (mm2s && i + 1 == count) d[i].control |= DMA_BD_CONTROL_EOF;
  }
}

void dma_start_chain(enum dma_channel ch, struct dma_descriptor* first, struct dma_descriptor* last,
                     uint32_t irq_enables, unsigned irq_threshold) {
  MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_CURDESC) = (uint32_t)(uintptr_t)first;
  dma_run(ch, irq_enables, irq_threshold);
  MMIO32(SLAMVP_AXI_DMA_BASE + (unsigned)(ch), DMA_TAILDESC) = (uint32_t)(uintptr_t)last;
}
