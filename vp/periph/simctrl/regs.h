/* Simulation control: how firmware ends the run. Writing EXIT ends the
 * simulation with the written value as the firmware's exit code. */
#ifndef SLAMVP_SIMCTRL_REGS_H
#define SLAMVP_SIMCTRL_REGS_H

#define SIMCTRL_EXIT 0x00u /* write: end the run with this exit code */
#define SIMCTRL_ID 0x04u   /* read: SIMCTRL_ID_VALUE, so firmware can tell it runs on slamvp */

#define SIMCTRL_ID_VALUE 0x534C5650u /* "SLVP" */

#endif
