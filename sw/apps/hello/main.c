/* The smallest firmware: a line on the console, exit code 0. */
#include <stdio.h>

int main(void) {
  printf("hello from the Cortex-A9\n");
  return 0;
}
