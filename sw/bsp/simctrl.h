/* Sim control from firmware (vp/periph/simctrl/regs.h): the scenario's
 * software settings (PARAM, doubles in two words) and the results the app
 * hands to the platform (reports, stage times, the end of a frame). Inline:
 * each is a register write or two. */
#ifndef SLAMVP_BSP_SIMCTRL_H
#define SLAMVP_BSP_SIMCTRL_H

#include <stdint.h>
#include <string.h>

#include "memory_map.h"
#include "mmio.h"
#include "simctrl/regs.h"

static inline void simctrl_write(uint32_t offset, uint32_t value) {
  MMIO32(SLAMVP_SIMCTRL_BASE, offset) = value;
}

static inline uint32_t simctrl_read(uint32_t offset) {
  return MMIO32(SLAMVP_SIMCTRL_BASE, offset);
}

static inline uint32_t simctrl_param(unsigned n) {
  return MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_PARAM(n));
}

/* An IEEE double in two registers, the low word at `offset`. */
static inline double simctrl_read_double(uint32_t offset) {
  const uint64_t bits = (uint64_t)MMIO32(SLAMVP_SIMCTRL_BASE, offset) |
                        (uint64_t)MMIO32(SLAMVP_SIMCTRL_BASE, offset + 4u) << 32;
  double value;
  memcpy(&value, &bits, sizeof value);
  return value;
}

/* A real-valued parameter, its low word at PARAM(low). */
static inline double simctrl_param_double(unsigned low) {
  return simctrl_read_double(SIMCTRL_PARAM(low));
}

/* `count` records of SIMCTRL_REPORT_* `kind` at `address`, for camera frame `frame`. */
static inline void simctrl_report(uint32_t kind, unsigned frame, uint32_t address, unsigned count) {
  simctrl_write(SIMCTRL_REPORT_FRAME, frame);
  simctrl_write(SIMCTRL_REPORT_ADDRESS, address);
  simctrl_write(SIMCTRL_REPORT_COUNT, count);
  simctrl_write(SIMCTRL_REPORT_COMMIT, kind);
}

static inline void simctrl_stage_begin(uint32_t stage) {
  simctrl_write(SIMCTRL_STAGE_BEGIN, stage);
}

static inline void simctrl_stage_end(uint32_t stage, unsigned frame) {
  simctrl_write(SIMCTRL_STAGE_FRAME, frame);
  simctrl_write(SIMCTRL_STAGE_END, stage);
}

/* The end of camera frame `frame`'s processing (processed 0: skipped). */
static inline void simctrl_frame_done(unsigned frame, int processed, unsigned matches) {
  simctrl_write(SIMCTRL_FRAME, frame);
  simctrl_write(SIMCTRL_FRAME_MATCHES, matches);
  simctrl_write(SIMCTRL_FRAME_DONE, processed ? 1u : 0u);
}

#endif
