#include "vdma.h"

#include "mmio.h"
#include "vdma/regs.h"

/* Both VDMAs (the grey stream's and the depth stream's) have the same
 * registers: each function works on one at `base`, inlined into the
 * public ones with their base a constant. */
static inline void reset_at(uint32_t base) {
  MMIO32(base, VDMA_S2MM_CR) = VDMA_CR_RESET;
}

static inline void start_at(uint32_t base, const struct vdma_s2mm_config* c) {
  uint32_t cr = VDMA_CR_RS | (c->circular ? VDMA_CR_CIRCULAR : 0u);
  if (c->frames_per_irq)
    cr |= VDMA_CR_FRMCNT_IRQ_EN | ((c->frames_per_irq & 0xFFu) << VDMA_CR_IRQ_FRAME_COUNT_SHIFT);
  if (c->error_irq) cr |= VDMA_CR_ERR_IRQ_EN;
  MMIO32(base, VDMA_S2MM_FRMSTORE) = c->buffer_count;
  for (unsigned i = 0; i < c->buffer_count; ++i)
    MMIO32(base, VDMA_S2MM_START_ADDRESS(i)) = c->buffers[i];
  MMIO32(base, VDMA_PARK_PTR) = 0;
  MMIO32(base, VDMA_S2MM_CR) = cr;
  MMIO32(base, VDMA_S2MM_HSIZE) = c->hsize;
  MMIO32(base, VDMA_S2MM_FRMDLY_STRIDE) = c->stride;
  MMIO32(base, VDMA_S2MM_VSIZE) = c->vsize; /* starts the channel */
}

void vdma_reset(void) {
  reset_at(SLAMVP_VDMA_BASE);
}

void vdma_s2mm_start(const struct vdma_s2mm_config* c) {
  start_at(SLAMVP_VDMA_BASE, c);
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

int vdma_mm2s_send(uint32_t address, uint32_t hsize, uint32_t vsize, uint32_t stride, int irq) {
  const uint32_t base = SLAMVP_VDMA_BASE;
  if (!(MMIO32(base, VDMA_MM2S_SR) & VDMA_SR_HALTED)) return -1;
  MMIO32(base, VDMA_MM2S_FRMSTORE) = 1;
  MMIO32(base, VDMA_MM2S_START_ADDRESS(0)) = address;
  /* RdFrmPtrRef 0; the write channel's park buffer kept. */
  MMIO32(base, VDMA_PARK_PTR) = MMIO32(base, VDMA_PARK_PTR) & (0x1Fu << VDMA_PARK_WR_REF_SHIFT);
  MMIO32(base, VDMA_MM2S_CR) = VDMA_CR_RS | VDMA_CR_FRAMECNT_EN |
                               (1u << VDMA_CR_IRQ_FRAME_COUNT_SHIFT) |
                               (irq ? VDMA_CR_FRMCNT_IRQ_EN | VDMA_CR_ERR_IRQ_EN : 0u);
  MMIO32(base, VDMA_MM2S_HSIZE) = hsize;
  MMIO32(base, VDMA_MM2S_FRMDLY_STRIDE) = stride;
  MMIO32(base, VDMA_MM2S_VSIZE) = vsize; /* starts the channel */
  return 0;
}

uint32_t vdma_mm2s_status(void) {
  return MMIO32(SLAMVP_VDMA_BASE, VDMA_MM2S_SR);
}

void vdma_mm2s_clear(uint32_t bits) {
  MMIO32(SLAMVP_VDMA_BASE, VDMA_MM2S_SR) = bits;
}

uint32_t vdma_version(void) {
  return MMIO32(SLAMVP_VDMA_BASE, VDMA_VERSION);
}

void depth_vdma_reset(void) {
  reset_at(SLAMVP_DEPTH_VDMA_BASE);
}

void depth_vdma_s2mm_start(const struct vdma_s2mm_config* c) {
  start_at(SLAMVP_DEPTH_VDMA_BASE, c);
}

uint32_t depth_vdma_s2mm_status(void) {
  return MMIO32(SLAMVP_DEPTH_VDMA_BASE, VDMA_S2MM_SR);
}

void depth_vdma_s2mm_clear(uint32_t bits) {
  MMIO32(SLAMVP_DEPTH_VDMA_BASE, VDMA_S2MM_SR) = bits;
}
