/* What camera_frames leaves in memory (symbol `camera_frames_results`), read
 * back by the platform's tests: little-endian 32-bit words. */
#ifndef CAMERA_FRAMES_RESULTS_H
#define CAMERA_FRAMES_RESULTS_H

#include <stdint.h>

#define CAMERA_FRAMES_COUNT 6u

struct camera_frames_results {
  uint32_t frames;
  uint32_t buffer[CAMERA_FRAMES_COUNT];     /* the buffer each frame went to */
  uint32_t done_ticks[CAMERA_FRAMES_COUNT]; /* global timer at each frame interrupt (low word) */
  uint32_t status;                          /* VDMASR after the stop */
  uint32_t version;                         /* VDMA_VERSION */
};

#endif
