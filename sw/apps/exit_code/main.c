/* Reports a failure: exits with code 3, as a test firmware does when a check fails. */
#include <stdio.h>

int main(void) {
  printf("failing on purpose\n");
  return 3;
}
