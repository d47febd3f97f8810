/* Simulation control: how firmware ends the run, learns the scenario's
 * software mapping, and reports its results to the platform's dumps.
 * Writing EXIT ends the simulation with the written value as the firmware's
 * exit code. */
#ifndef SLAMVP_SIMCTRL_REGS_H
#define SLAMVP_SIMCTRL_REGS_H

#define SIMCTRL_EXIT 0x00u    /* write: end the run with this exit code */
#define SIMCTRL_ID 0x04u      /* read: SIMCTRL_ID_VALUE, so firmware can tell it runs on slamvp */
#define SIMCTRL_MAPPING 0x08u /* read: software.mapping, SIMCTRL_MAPPING_* bits */

/* A feature list the firmware got (from the IP or its own extraction):
 * `count` 24-byte feature records (ip/fast_brief/regs.h) at ADDRESS in DDR,
 * for camera frame FRAME. Writing REPORT_COMMIT with SIMCTRL_REPORT_FEATURES
 * hands it over: frames.csv's features and, with run.dump_features,
 * features/frame_NNNNNN.csv. A list the platform cannot read is a bus error. */
#define SIMCTRL_REPORT_FRAME 0x10u
#define SIMCTRL_REPORT_ADDRESS 0x14u
#define SIMCTRL_REPORT_COUNT 0x18u
#define SIMCTRL_REPORT_COMMIT 0x1Cu

#define SIMCTRL_ID_VALUE 0x534C5650u         /* "SLVP" */
#define SIMCTRL_MAPPING_EXTRACT_SW (1u << 0) /* software.mapping.extract: sw */
#define SIMCTRL_REPORT_FEATURES 1u

#endif
