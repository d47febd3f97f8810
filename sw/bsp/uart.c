/* Polled console on the Zynq UART1 (register map shared with the model). */
#include "uart.h"

#include <stdint.h>

#include "mmio.h"
#include "uart/regs.h"


void uart_init(void) {
  MMIO32(SLAMVP_UART1_BASE, UART_CR) = UART_CR_TXEN;
}

void uart_putc(char c) {
  while (MMIO32(SLAMVP_UART1_BASE, UART_SR) & UART_SR_TXFULL) {
  }
  MMIO32(SLAMVP_UART1_BASE, UART_FIFO) = (uint8_t)c;
}
