/* The HOOFR front end's extraction and matching, as the hoofr and frontend
 * apps share them: the camera's frames through the VDMA into a ring, each
 * frame's keypoints from the HOOFR extractor IP (its list through the AXI
 * DMA's S2MM channel, three list buffers in turn) or from the CPU
 * (hoofr_extract_sw on the newest frame, or on every frame in order), and
 * matching of a query table against a candidate table on the HOOFR matcher
 * IP or the CPU, then the threshold and ratio test of software.hoofr. Each
 * step is a sim-control stage, traced, and reported (keypoints, skipped
 * frames, matches). Settings and sizes are the platform's; anything that
 * cannot be right (a missed or malformed list, a frame overwritten before
 * the CPU is done with it, a matcher error) ends the run (exit 1) with the
 * app's name, the frame and the reason. */
#ifndef SLAMVP_HOOFR_PIPELINE_H
#define SLAMVP_HOOFR_PIPELINE_H

#include <stdint.h>

#include "hoofr_extract.h"
#include "hoofr_match.h"
#include "platform.h"
#include "simctrl/regs.h"

#define HOOFR_PIPELINE_MAX_BUFFERS 32u /* the VDMA's FRMSTORE */
#define HOOFR_PIPELINE_LISTS 3u        /* the IP's lists: previous, current, next */

struct hoofr_pipeline {
  const char* app;
  int extract_sw, match_sw; /* software.mapping.hoofr_extract / hoofr_match: sw */
  int drop_late_frames;     /* CPU extraction: the newest frame (1) or every frame (0) */
  struct hoofr_extract_config config;
  unsigned cells, capacity; /* cells of the grid; records a list holds, with the end record */
  unsigned max_distance, ratio_percent; /* software.hoofr */
  struct platform_camera camera;
  uint32_t line_bytes;
  unsigned frame_buffers;
  uint32_t buffers[HOOFR_PIPELINE_MAX_BUFFERS];
  uint32_t lists[HOOFR_PIPELINE_LISTS];
  void* scratch; /* the CPU's extraction scratch */
  struct hoofr_match_result* results;
  struct simctrl_match* matches;
  /* Progress: the frame being processed, frames processed, skipped. */
  unsigned frame, processed, next_unreported, skipped;
};

/* A frame's keypoints: `count` records in cell order at `list`. */
struct hoofr_frame {
  unsigned frame;
  uint32_t list;
  unsigned count, dropped;
};

/* Reads the mapping, the extractor's settings and software.hoofr, checks
 * the IPs the mapping needs, registers their interrupts (and the VDMA's),
 * and takes the frame ring (`frame_buffers`, 3 to 32), the lists, the
 * CPU's scratch and the match buffers from the platform's memory. */
void hoofr_pipeline_init(struct hoofr_pipeline* p, const char* app, unsigned frame_buffers,
                         int drop_late_frames);
/* Starts the VDMA (and the DMA and the IP when extraction is hw). */
void hoofr_pipeline_start(struct hoofr_pipeline* p);
/* The next frame's keypoints (the extract stage): the IP's next list, or
 * the CPU's extraction of the next frame to take; frames skipped on the way
 * reported as such, the keypoints reported. */
struct hoofr_frame hoofr_pipeline_extract(struct hoofr_pipeline* p);
/* Matching (the match stage) of `queries` against `candidates` for camera
 * frame `frame`: the results in p->results, the threshold and ratio test,
 * the matches reported. `best` (queries->count entries, or NULL) receives
 * each query's accepted match, or HOOFR_MATCH_NONE. Returns the accepted. */
unsigned hoofr_pipeline_match(struct hoofr_pipeline* p, const struct hoofr_match_table* queries,
                              const struct hoofr_match_table* candidates, unsigned frame,
                              uint16_t* best);
/* The frame's end: processed, with `matches` accepted. */
void hoofr_pipeline_frame_done(struct hoofr_pipeline* p, unsigned frame, unsigned matches);

#endif
