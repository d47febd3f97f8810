#ifndef SLAMVP_BSP_UART_H
#define SLAMVP_BSP_UART_H

void uart_init(void);
void uart_putc(char c);

#endif
