/* UART register map: the subset of the Zynq's Cadence UART (Zynq-7000 TRM,
 * appendix B.33) a polled console needs. Shared by the model and the BSP. */
#ifndef SLAMVP_UART_REGS_H
#define SLAMVP_UART_REGS_H

#define UART_CR 0x00u   /* control: TXEN bit 4, RXEN bit 2 */
#define UART_MR 0x04u   /* mode (accepted, no effect in the model) */
#define UART_SR 0x2Cu   /* channel status */
#define UART_FIFO 0x30u /* TX/RX FIFO: a write sends one byte */

#define UART_CR_TXEN (1u << 4)
#define UART_SR_TXEMPTY (1u << 3)
#define UART_SR_TXFULL (1u << 4)

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). */
#define UART_REGISTERS(R)                                                                 \
  R(CR, UART_CR, 1, 0, RW, 0, 0xFFFFFFFFu, "control: TXEN bit 4, RXEN bit 2 (no effect)") \
  R(MR, UART_MR, 1, 0, RW, 0, 0xFFFFFFFFu, "mode (no effect)")                            \
  R(SR, UART_SR, 1, 0, RO, UART_SR_TXEMPTY, 0, "status: the transmitter is always empty") \
  R(FIFO, UART_FIFO, 1, 0, RW, 0, 0, "write: send the low byte; reads 0")

#endif
