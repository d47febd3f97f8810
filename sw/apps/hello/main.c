/* The smallest firmware: a line on the console inside a traced phase, exit 0. */
#include <stdio.h>

#include "trace.h"

int main(void) {
  trace_begin(1, "hello");
  printf("hello from the Cortex-A9\n");
  trace_end(1);
  return 0;
}
