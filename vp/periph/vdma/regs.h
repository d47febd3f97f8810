/* AXI VDMA (Xilinx PG020 v6.3), the read channel MM2S and the write channel
 * S2MM: the registers the Linux xilinx_vdma driver and bare-metal drivers
 * use. Shared by the model (vp/periph/vdma) and the firmware driver
 * (sw/drivers/vdma). */
#ifndef SLAMVP_VDMA_REGS_H
#define SLAMVP_VDMA_REGS_H

#define VDMA_MM2S_CR 0x00u       /* MM2S_VDMACR: the bits of VDMA_CR_* */
#define VDMA_MM2S_SR 0x04u       /* MM2S_VDMASR: the bits of VDMA_SR_* */
#define VDMA_MM2S_FRMSTORE 0x18u /* frame buffers used, 1..16 */
#define VDMA_MM2S_VSIZE 0x50u    /* lines per frame; writing it (with RS set) starts the channel */
#define VDMA_MM2S_HSIZE 0x54u    /* bytes per line */
#define VDMA_MM2S_FRMDLY_STRIDE 0x58u /* 15:0 stride in bytes */
#define VDMA_MM2S_START_ADDRESS(n) (0x5Cu + 4u * (n))
#define VDMA_MM2S_MAX_FRAMES 16u /* the start addresses 0x5C..0x98 */
#define VDMA_PARK_PTR \
  0x28u /* 4:0 RdFrmPtrRef, 12:8 WrFrmPtrRef, 20:16 RdFrmStore, 28:24 WrFrmStore */
#define VDMA_VERSION 0x2Cu
#define VDMA_S2MM_CR 0x30u       /* S2MM_VDMACR */
#define VDMA_S2MM_SR 0x34u       /* S2MM_VDMASR */
#define VDMA_S2MM_FRMSTORE 0x48u /* frame buffers used, 1..32 */
#define VDMA_S2MM_VSIZE 0xA0u    /* lines per frame; writing it (with RS set) starts the channel */
#define VDMA_S2MM_HSIZE 0xA4u    /* bytes per line */
#define VDMA_S2MM_FRMDLY_STRIDE 0xA8u /* 15:0 stride in bytes, 28:24 frame delay */
#define VDMA_S2MM_START_ADDRESS(n) (0xACu + 4u * (n))

#define VDMA_MAX_FRAMES 32u
#define VDMA_VERSION_VALUE 0x63000000u /* v6.3 */

/* S2MM_VDMACR */
#define VDMA_CR_RS (1u << 0)
#define VDMA_CR_CIRCULAR (1u << 1) /* 1: circular through the frame buffers, 0: park */
#define VDMA_CR_RESET (1u << 2)
#define VDMA_CR_FRAMECNT_EN (1u << 4) /* halt after IRQFrameCount frames (MM2S: one-shot sends) */
#define VDMA_CR_FRMCNT_IRQ_EN (1u << 12)
#define VDMA_CR_ERR_IRQ_EN (1u << 14)
#define VDMA_CR_IRQ_FRAME_COUNT_SHIFT 16 /* 23:16: frames per frame-count interrupt */

/* S2MM_VDMASR (interrupt bits 12-14 and error bits 4-11, 15: write 1 to clear) */
#define VDMA_SR_HALTED (1u << 0)
#define VDMA_SR_INT_ERR \
  (1u << 4) /* internal: here, a line dropped because the line buffer was full */
#define VDMA_SR_SLV_ERR (1u << 5)   /* a write got SLVERR */
#define VDMA_SR_DEC_ERR (1u << 6)   /* a write got DECERR (no memory at the address) */
#define VDMA_SR_SOF_EARLY (1u << 7) /* a frame ended before VSIZE lines */
#define VDMA_SR_EOL_EARLY (1u << 8) /* a line shorter than HSIZE */
#define VDMA_SR_SOF_LATE (1u << 11) /* a frame with more than VSIZE lines */
#define VDMA_SR_FRMCNT_IRQ (1u << 12)
#define VDMA_SR_ERR_IRQ (1u << 14)
#define VDMA_SR_EOL_LATE (1u << 15)      /* a line longer than HSIZE */
#define VDMA_SR_IRQ_FRAME_COUNT_SHIFT 16 /* 23:16: frames left until the next interrupt */

#define VDMA_SR_ERROR_BITS                                                                       \
  (VDMA_SR_INT_ERR | VDMA_SR_SLV_ERR | VDMA_SR_DEC_ERR | VDMA_SR_SOF_EARLY | VDMA_SR_EOL_EARLY | \
   VDMA_SR_SOF_LATE | VDMA_SR_EOL_LATE)
#define VDMA_SR_W1C_BITS (VDMA_SR_ERROR_BITS | VDMA_SR_FRMCNT_IRQ | VDMA_SR_ERR_IRQ)

#define VDMA_PARK_RD_REF_SHIFT 0
#define VDMA_PARK_RD_STORE_SHIFT 16
#define VDMA_PARK_WR_REF_SHIFT 8
#define VDMA_PARK_WR_STORE_SHIFT 24

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). */
#define VDMA_REGISTERS(R)                                                                         \
  R(MM2S_CR, VDMA_MM2S_CR, 1, 0, RW, 0, 0xFFFFFFFFu,                                              \
    "RS, Circular_Park, Reset, FrameCntEn 4, interrupt enables, IRQFrameCount 23:16")             \
  R(MM2S_SR, VDMA_MM2S_SR, 1, 0, W1C, 0, VDMA_SR_W1C_BITS,                                        \
    "Halted, error and interrupt bits (W1C), frames to the next interrupt 23:16")                 \
  R(MM2S_FRMSTORE, VDMA_MM2S_FRMSTORE, 1, 0, RW, 3, 0x1Fu, "frame buffers used (1..16)")          \
  R(MM2S_VSIZE, VDMA_MM2S_VSIZE, 1, 0, RW, 0, 0x1FFFu, "lines per frame; starts the channel")     \
  R(MM2S_HSIZE, VDMA_MM2S_HSIZE, 1, 0, RW, 0, 0xFFFFu, "bytes per line")                          \
  R(MM2S_FRMDLY_STRIDE, VDMA_MM2S_FRMDLY_STRIDE, 1, 0, RW, 0, 0xFFFFu, "15:0 line stride, bytes") \
  R(MM2S_START_ADDRESS, VDMA_MM2S_START_ADDRESS(0), VDMA_MM2S_MAX_FRAMES, 4, RW, 0, 0xFFFFFFFFu,  \
    "frame buffer n's address")                                                                   \
  R(PARK_PTR, VDMA_PARK_PTR, 1, 0, RW, 0,                                                         \
    (0x1Fu << VDMA_PARK_WR_REF_SHIFT) | (0x1Fu << VDMA_PARK_RD_REF_SHIFT),                        \
    "4:0 RdFrmPtrRef, 12:8 WrFrmPtrRef (park mode's buffers); 20:16 RdFrmStore, 28:24 "           \
    "WrFrmStore (the buffers being read and written)")                                            \
  R(VERSION, VDMA_VERSION, 1, 0, RO, VDMA_VERSION_VALUE, 0, "IP version (v6.3)")                  \
  R(S2MM_CR, VDMA_S2MM_CR, 1, 0, RW, 0, 0xFFFFFFFFu,                                              \
    "RS, Circular_Park, Reset, interrupt enables, IRQFrameCount 23:16")                           \
  R(S2MM_SR, VDMA_S2MM_SR, 1, 0, W1C, 0, VDMA_SR_W1C_BITS,                                        \
    "Halted, error and interrupt bits (W1C), frames to the next interrupt 23:16")                 \
  R(S2MM_FRMSTORE, VDMA_S2MM_FRMSTORE, 1, 0, RW, 3, 0x3Fu, "frame buffers used (1..32)")          \
  R(S2MM_VSIZE, VDMA_S2MM_VSIZE, 1, 0, RW, 0, 0x1FFFu, "lines per frame; starts the channel")     \
  R(S2MM_HSIZE, VDMA_S2MM_HSIZE, 1, 0, RW, 0, 0xFFFFu, "bytes per line")                          \
  R(S2MM_FRMDLY_STRIDE, VDMA_S2MM_FRMDLY_STRIDE, 1, 0, RW, 0, 0xFFFFu, "15:0 line stride, bytes") \
  R(S2MM_START_ADDRESS, VDMA_S2MM_START_ADDRESS(0), VDMA_MAX_FRAMES, 4, RW, 0, 0xFFFFFFFFu,       \
    "frame buffer n's address")

#endif
