/* Reads an address nothing is mapped at: the run must end with a fault that
 * names the PC and the address. */
#include <stdint.h>
#include <stdio.h>

#define UNMAPPED 0x30000000u /* between the DDR (512 MiB) and the programmable logic */

int main(void) {
  printf("reading %08x\n", (unsigned)UNMAPPED);
  uint32_t value = *(volatile uint32_t*)UNMAPPED;
  printf("read %08x: not reached\n", (unsigned)value);
  return 1;
}
