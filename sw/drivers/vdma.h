/* AXI VDMA driver: the write channel (S2MM: frame buffers, geometry,
 * circular or park mode, frame-count interrupts) and the read channel (MM2S:
 * one stored frame at a time out to the vision IPs). Registers:
 * vp/periph/vdma/regs.h. The vdma_* functions drive the grey stream's VDMA,
 * depth_vdma_* the depth stream's. */
#ifndef SLAMVP_DRIVER_VDMA_H
#define SLAMVP_DRIVER_VDMA_H

#include <stdint.h>

struct vdma_s2mm_config {
  const uint32_t* buffers; /* frame-buffer addresses */
  unsigned buffer_count;   /* 1..32 */
  uint32_t hsize;          /* bytes per line */
  uint32_t vsize;          /* lines per frame */
  uint32_t stride;         /* bytes between line starts */
  int circular;            /* 1: cycle through the buffers, 0: park on buffer 0 */
  unsigned frames_per_irq; /* 0: no frame-count interrupt */
  int error_irq;           /* interrupt on errors too */
};

void vdma_reset(void);
/* Programs the channel and starts it (RS, then VSIZE last, as PG020 asks). */
void vdma_s2mm_start(const struct vdma_s2mm_config* config);
void vdma_s2mm_stop(void);
uint32_t vdma_s2mm_status(void);
/* Clears status bits (interrupt and error bits are write-1-to-clear). */
void vdma_s2mm_clear(uint32_t bits);
/* The frame buffer being written (PARK_PTR.WrFrmStore). */
unsigned vdma_s2mm_current_buffer(void);
uint32_t vdma_version(void);

/* The read channel: sends the frame at `address` (hsize bytes a line, vsize
 * lines, stride bytes between line starts) once, parked on buffer 0 with
 * FrameCntEn and IRQFrameCount 1, so the channel halts after it (and with
 * `irq`, interrupts as its last pixel goes out). Returns 0, or -1 when the
 * channel is still sending a frame (not halted). */
int vdma_mm2s_send(uint32_t address, uint32_t hsize, uint32_t vsize, uint32_t stride, int irq);
uint32_t vdma_mm2s_status(void);
void vdma_mm2s_clear(uint32_t bits);

/* The depth stream's VDMA (platform.depth_vdma, SLAMVP_DEPTH_VDMA_BASE):
 * the same channel; hsize and stride count bytes of its 16-bit pixels. */
void depth_vdma_reset(void);
void depth_vdma_s2mm_start(const struct vdma_s2mm_config* config);
uint32_t depth_vdma_s2mm_status(void);
void depth_vdma_s2mm_clear(uint32_t bits);

#endif
