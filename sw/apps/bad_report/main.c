/* Reports a feature list the platform cannot read (it lies outside the
 * DDR): sim control answers with an error and the run must end with a fault
 * that says why. */
#include <stdint.h>
#include <stdio.h>

#include "mmio.h"
#include "simctrl/regs.h"


int main(void) {
  printf("reporting a list at 30000000\n");
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_FRAME) = 0;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_ADDRESS) = 0x30000000u;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_COUNT) = 1;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_COMMIT) = SIMCTRL_REPORT_FEATURES;
  printf("reported: not reached\n");
  return 1;
}
