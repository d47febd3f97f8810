/* Polled console on the Zynq UART1 (register map shared with the model). */
#include "uart.h"

#include <stdint.h>

#include "memory_map.h"
#include "uart/regs.h"

#define REG(offset) (*(volatile uint32_t*)(SLAMVP_UART1_BASE + (offset)))

void uart_init(void) {
  REG(UART_CR) = UART_CR_TXEN;
}

void uart_putc(char c) {
  while (REG(UART_SR) & UART_SR_TXFULL) {
  }
  REG(UART_FIFO) = (uint8_t)c;
}
