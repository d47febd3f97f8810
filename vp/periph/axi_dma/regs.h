/* AXI DMA (Xilinx PG021 v7.1): the registers and scatter-gather descriptor
 * layout the Linux xilinx_dma driver uses. MM2S (memory to stream) at 0x00,
 * S2MM (stream to memory) at 0x30. Shared by the model (vp/periph/axi_dma)
 * and the firmware driver (sw/drivers/dma). */
#ifndef SLAMVP_AXI_DMA_REGS_H
#define SLAMVP_AXI_DMA_REGS_H

#define DMA_MM2S 0x00u
#define DMA_S2MM 0x30u
/* Per channel, from its base: */
#define DMA_CR 0x00u
#define DMA_SR 0x04u
#define DMA_CURDESC 0x08u
#define DMA_CURDESC_MSB 0x0Cu
#define DMA_TAILDESC 0x10u /* writing it (RS set, SG) starts the descriptors up to it */
#define DMA_TAILDESC_MSB 0x14u
#define DMA_ADDR 0x18u /* SA (MM2S) / DA (S2MM), simple mode */
#define DMA_ADDR_MSB 0x1Cu
#define DMA_LENGTH 0x28u /* simple mode: writing it starts the transfer */
#define DMA_SG_CTL 0x2Cu /* at 0x2C only (cache/user bits; accepted, no effect) */

/* DMACR */
#define DMA_CR_RS (1u << 0)
#define DMA_CR_RESET (1u << 2)
#define DMA_CR_CYCLIC (1u << 4)
#define DMA_CR_IOC_IRQ_EN (1u << 12)
#define DMA_CR_DLY_IRQ_EN (1u << 13)
#define DMA_CR_ERR_IRQ_EN (1u << 14)
#define DMA_CR_IRQ_THRESHOLD_SHIFT 16 /* 23:16: completions per IOC interrupt (SG) */
#define DMA_CR_IRQ_DELAY_SHIFT 24     /* 31:24: delay timeout, in 125 DMA clocks */

/* DMASR (bits 12-14 write 1 to clear) */
#define DMA_SR_HALTED (1u << 0)
#define DMA_SR_IDLE (1u << 1)
#define DMA_SR_SG_INCLD (1u << 3)
#define DMA_SR_INT_ERR (1u << 4) /* a zero length, or a packet longer than the buffer */
#define DMA_SR_SLV_ERR (1u << 5)
#define DMA_SR_DEC_ERR (1u << 6) /* an address no memory decodes */
#define DMA_SR_SG_INT_ERR (1u << 8)
#define DMA_SR_SG_SLV_ERR (1u << 9)
#define DMA_SR_SG_DEC_ERR (1u << 10)
#define DMA_SR_IOC_IRQ (1u << 12)
#define DMA_SR_DLY_IRQ (1u << 13)
#define DMA_SR_ERR_IRQ (1u << 14)

#define DMA_LENGTH_MASK 0x03FFFFFFu /* 26-bit buffer length register */
#define DMA_SR_W1C_BITS (DMA_SR_IOC_IRQ | DMA_SR_DLY_IRQ | DMA_SR_ERR_IRQ)

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). The two channels
 * have the same registers at DMA_MM2S and DMA_S2MM; SG_CTL is MM2S's only. */
#define DMA_CHANNEL_REGISTERS(R, CH, base, ADDR)                                                \
  R(CH##_DMACR, base + DMA_CR, 1, 0, RW, 0, 0xFFFFFFFFu,                                        \
    "RS, Reset, Cyclic, interrupt enables, IRQThreshold 23:16, IRQDelay 31:24")                 \
  R(CH##_DMASR, base + DMA_SR, 1, 0, W1C, 0, DMA_SR_W1C_BITS,                                   \
    "Halted, Idle, SGIncld, error bits; IOC, Dly, Err interrupts (W1C)")                        \
  R(CH##_CURDESC, base + DMA_CURDESC, 1, 0, RW, 0, ~0x3Fu,                                      \
    "SG: the current descriptor (halted only)")                                                 \
  R(CH##_CURDESC_MSB, base + DMA_CURDESC_MSB, 1, 0, RW, 0, 0, "upper address bits: 0")          \
  R(CH##_TAILDESC, base + DMA_TAILDESC, 1, 0, RW, 0, ~0x3Fu, "SG: the last descriptor; starts") \
  R(CH##_TAILDESC_MSB, base + DMA_TAILDESC_MSB, 1, 0, RW, 0, 0, "upper address bits: 0")        \
  R(CH##_##ADDR, base + DMA_ADDR, 1, 0, RW, 0, 0xFFFFFFFFu, "simple mode: the buffer")          \
  R(CH##_##ADDR##_MSB, base + DMA_ADDR_MSB, 1, 0, RW, 0, 0, "upper address bits: 0")            \
  R(CH##_LENGTH, base + DMA_LENGTH, 1, 0, RW, 0, DMA_LENGTH_MASK,                               \
    "simple mode: bytes; writing starts (S2MM: the bytes received)")
#define DMA_REGISTERS(R)                                                               \
  DMA_CHANNEL_REGISTERS(R, MM2S, DMA_MM2S, SA)                                         \
  R(SG_CTL, DMA_SG_CTL, 1, 0, RW, 0, 0, "SG cache and user bits: accepted, no effect") \
  DMA_CHANNEL_REGISTERS(R, S2MM, DMA_S2MM, DA)

/* Scatter-gather descriptor: 0x40 bytes, 64-byte aligned. */
#define DMA_BD_NXTDESC 0x00u
#define DMA_BD_NXTDESC_MSB 0x04u
#define DMA_BD_BUFFER 0x08u
#define DMA_BD_BUFFER_MSB 0x0Cu
#define DMA_BD_CONTROL 0x18u /* 25:0 buffer length, 26 TXEOF, 27 TXSOF */
#define DMA_BD_STATUS                                                         \
  0x1Cu /* 25:0 bytes transferred, 26 RXEOF, 27 RXSOF, 28-30 errors, 31 Cmplt \
         */
#define DMA_BD_SIZE 0x40u

#define DMA_BD_CONTROL_EOF (1u << 26)
#define DMA_BD_CONTROL_SOF (1u << 27)
#define DMA_BD_STATUS_EOF (1u << 26)
#define DMA_BD_STATUS_SOF (1u << 27)
#define DMA_BD_STATUS_INT_ERR (1u << 28)
#define DMA_BD_STATUS_SLV_ERR (1u << 29)
#define DMA_BD_STATUS_DEC_ERR (1u << 30)
#define DMA_BD_STATUS_CMPLT (1u << 31)

#endif
