#include "vdma.h"

#include "mmio.h"
#include "vdma/regs.h"


void vdma_reset(void) {
  MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_CR) = VDMA_CR_RESET;
}

void vdma_s2mm_start(const struct vdma_s2mm_config* c) {
  uint32_t cr = VDMA_CR_RS | (c->circular ? VDMA_CR_CIRCULAR : 0u);
  if (c->frames_per_irq)
    cr |= VDMA_CR_FRMCNT_IRQ_EN | ((c->frames_per_irq & 0xFFu) << VDMA_CR_IRQ_FRAME_COUNT_SHIFT);
  if (c->error_irq) cr |= VDMA_CR_ERR_IRQ_EN;
  MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_FRMSTORE) = c->buffer_count;
  for (unsigned i = 0; i < c->buffer_count; ++i) MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_START_ADDRESS(i)) = c->buffers[i];
  MMIO32(SLAMVP_VDMA_BASE, VDMA_PARK_PTR) = 0;
  MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_CR) = cr;
  MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_HSIZE) = c->hsize;
  MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_FRMDLY_STRIDE) = c->stride;
  MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_VSIZE) = c->vsize; /* starts the channel */
}

void vdma_s2mm_stop(void) {
  MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_CR) = MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_CR) & ~VDMA_CR_RS;
  while (!(MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_SR) & VDMA_SR_HALTED)) {
  }
}

uint32_t vdma_s2mm_status(void) {
  return MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_SR);
}

void vdma_s2mm_clear(uint32_t bits) {
  MMIO32(SLAMVP_VDMA_BASE, VDMA_S2MM_SR) = bits;
}

unsigned vdma_s2mm_current_buffer(void) {
  return (MMIO32(SLAMVP_VDMA_BASE, VDMA_PARK_PTR) >> VDMA_PARK_WR_STORE_SHIFT) & 0x1Fu;
}

uint32_t vdma_version(void) {
  return MMIO32(SLAMVP_VDMA_BASE, VDMA_VERSION);
}
