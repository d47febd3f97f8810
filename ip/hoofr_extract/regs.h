/* HOOFR extractor IP (seed 000): its AXI4-Lite registers and the records it
 * sends on its AXI4-Stream output (into the AXI DMA's S2MM channel). Shared
 * by the model (ip/hoofr_extract/model.h), the firmware driver
 * (sw/drivers/hoofr_extract.h) and the software twin; plain C. */
#ifndef HOOFR_EXTRACT_REGS_H
#define HOOFR_EXTRACT_REGS_H

#include <stdint.h>

#define HOOFR_EXTRACT_ID 0x00u            /* read: HOOFR_EXTRACT_ID_VALUE */
#define HOOFR_EXTRACT_CONTROL 0x04u       /* enable, interrupt enables */
#define HOOFR_EXTRACT_THRESHOLD 0x08u     /* 7:0: the FAST threshold t */
#define HOOFR_EXTRACT_TOP_K 0x0Cu         /* keypoints a cell keeps, 1..per_cell */
#define HOOFR_EXTRACT_MAX_KEYPOINTS 0x10u /* 15:0: keypoints sent per frame at most */
#define HOOFR_EXTRACT_GRID 0x14u          /* read: the IP's cell grid (HOOFR_GRID_*) */
#define HOOFR_EXTRACT_STATUS 0x18u        /* read only */
#define HOOFR_EXTRACT_KEYPOINTS 0x1Cu     /* read: keypoints sent in the last frame */
#define HOOFR_EXTRACT_CORNERS 0x20u       /* read: FAST corners in the cells, last frame */
#define HOOFR_EXTRACT_FULL_CELLS 0x24u    /* read: cells that found more than per_cell corners */
#define HOOFR_EXTRACT_DROPPED 0x28u       /* read: keypoints beyond MAX_KEYPOINTS, last frame */
#define HOOFR_EXTRACT_LOST 0x2Cu          /* read: keypoints lost to a full record buffer */
#define HOOFR_EXTRACT_FRAME_ID 0x30u      /* read: camera frame number of the last frame */
#define HOOFR_EXTRACT_IRQ_STATUS 0x34u    /* interrupt bits; write 1 to clear */
#define HOOFR_EXTRACT_FRAMES 0x38u        /* read: frames processed since reset */

#define HOOFR_EXTRACT_ID_VALUE 0x48585431u /* "HXT1" */

/* CONTROL. ENABLE, THRESHOLD, TOP_K and MAX_KEYPOINTS are taken at a
 * frame's start; changes apply from the next one. */
#define HOOFR_EXTRACT_CONTROL_ENABLE (1u << 0)
#define HOOFR_EXTRACT_CONTROL_IRQ_FRAME (1u << 8) /* interrupt at each frame's end record */
#define HOOFR_EXTRACT_CONTROL_IRQ_OVERFLOW \
  (1u << 9) /* at a frame's first dropped or lost keypoint */
#define HOOFR_EXTRACT_CONTROL_BITS                                  \
  (HOOFR_EXTRACT_CONTROL_ENABLE | HOOFR_EXTRACT_CONTROL_IRQ_FRAME | \
   HOOFR_EXTRACT_CONTROL_IRQ_OVERFLOW)

/* GRID (the IP's generics) */
#define HOOFR_GRID_CELLS_X(v) ((v)&0xFFu)
#define HOOFR_GRID_CELLS_Y(v) (((v) >> 8) & 0xFFu)
#define HOOFR_GRID_PER_CELL(v) \
  (((v) >> 16) & 0xFFu)                            /* corners a cell keeps, first in raster order */
#define HOOFR_GRID_BORDER(v) (((v) >> 24) & 0xFFu) /* pixels left out on every side */
#define HOOFR_GRID_VALUE(cells_x, cells_y, per_cell, border)                         \
  ((uint32_t)(cells_x) | ((uint32_t)(cells_y) << 8) | ((uint32_t)(per_cell) << 16) | \
   ((uint32_t)(border) << 24))

/* STATUS */
#define HOOFR_EXTRACT_STATUS_BUSY (1u << 0) /* a frame is being processed */
#define HOOFR_EXTRACT_STATUS_OVERFLOW \
  (1u << 1)                                 /* the last frame dropped keypoints (MAX_KEYPOINTS) */
#define HOOFR_EXTRACT_STATUS_LOST (1u << 2) /* the last frame lost keypoints (buffer full) */
#define HOOFR_EXTRACT_STATUS_SKIPPED                                                               \
  (1u << 3)                                      /* the last start of frame found no room: skipped \
                                                  */
#define HOOFR_EXTRACT_STATUS_CELL_FULL (1u << 4) /* some cell of the last frame dropped corners */

/* IRQ_STATUS */
#define HOOFR_EXTRACT_IRQ_FRAME (1u << 0)
#define HOOFR_EXTRACT_IRQ_OVERFLOW (1u << 1)

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). THRESHOLD,
 * TOP_K, MAX_KEYPOINTS and GRID reset to ips.hoofr_extract's settings. */
#define HOOFR_EXTRACT_REGISTERS(R)                                                                \
  R(ID, HOOFR_EXTRACT_ID, 1, 0, RO, HOOFR_EXTRACT_ID_VALUE, 0, "\"HXT1\"")                        \
  R(CONTROL, HOOFR_EXTRACT_CONTROL, 1, 0, RW, 0, HOOFR_EXTRACT_CONTROL_BITS,                      \
    "ENABLE, IRQ_FRAME, IRQ_OVERFLOW (taken at a frame's start)")                                 \
  R(THRESHOLD, HOOFR_EXTRACT_THRESHOLD, 1, 0, RW, 0, 0xFFu, "the FAST threshold t")               \
  R(TOP_K, HOOFR_EXTRACT_TOP_K, 1, 0, RW, 0, 0xFFu,                                               \
    "keypoints a cell keeps, the highest Hessian responses (1..per_cell)")                        \
  R(MAX_KEYPOINTS, HOOFR_EXTRACT_MAX_KEYPOINTS, 1, 0, RW, 0, 0xFFFFu, "keypoints sent per frame") \
  R(GRID, HOOFR_EXTRACT_GRID, 1, 0, RO, 0, 0,                                                     \
    "cells_x 7:0, cells_y 15:8, per_cell 23:16, border 31:24")                                    \
  R(STATUS, HOOFR_EXTRACT_STATUS, 1, 0, RO, 0, 0, "BUSY, OVERFLOW, LOST, SKIPPED, CELL_FULL")     \
  R(KEYPOINTS, HOOFR_EXTRACT_KEYPOINTS, 1, 0, RO, 0, 0, "keypoints sent in the last frame")       \
  R(CORNERS, HOOFR_EXTRACT_CORNERS, 1, 0, RO, 0, 0, "FAST corners in the cells, last frame")      \
  R(FULL_CELLS, HOOFR_EXTRACT_FULL_CELLS, 1, 0, RO, 0, 0,                                         \
    "cells that found more than per_cell corners, last frame")                                    \
  R(DROPPED, HOOFR_EXTRACT_DROPPED, 1, 0, RO, 0, 0, "beyond MAX_KEYPOINTS in the last frame")     \
  R(LOST, HOOFR_EXTRACT_LOST, 1, 0, RO, 0, 0, "lost to a full record buffer in the last frame")   \
  R(FRAME_ID, HOOFR_EXTRACT_FRAME_ID, 1, 0, RO, 0, 0, "camera frame number of the last frame")    \
  R(IRQ_STATUS, HOOFR_EXTRACT_IRQ_STATUS, 1, 0, W1C, 0, 0xFFFFFFFFu, "IRQ_FRAME, IRQ_OVERFLOW")   \
  R(FRAMES, HOOFR_EXTRACT_FRAMES, 1, 0, RO, 0, 0, "frames processed since reset")

/* The output stream: one packet per frame, a 48-byte record per keypoint
 * (cell by cell in raster order of the cells, within a cell in raster
 * order), then an end record that carries tlast. Little-endian. */
#define HOOFR_RECORD_BYTES 48u
#define HOOFR_DESCRIPTOR_BYTES 32u
#define HOOFR_KIND_KEYPOINT 0u
#define HOOFR_KIND_END 1u
/* End-record flags */
#define HOOFR_END_OVERFLOW (1u << 0)  /* keypoints were dropped (MAX_KEYPOINTS) */
#define HOOFR_END_LOST (1u << 1)      /* keypoints were lost (record buffer full) */
#define HOOFR_END_CELL_FULL (1u << 2) /* some cell dropped corners beyond per_cell */

struct hoofr_record {
  uint16_t x, y; /* keypoint: its pixel; end record: 0xFFFF, 0xFFFF */
  uint16_t cell; /* keypoint: cy * cells_x + cx; end record: 0xFFFF */
  uint8_t kind;  /* HOOFR_KIND_* */
  uint8_t flags; /* end record: HOOFR_END_* */
  union {
    struct {
      int64_t response;                           /* Hessian Dxx * Dyy - Dxy^2 */
      uint8_t descriptor[HOOFR_DESCRIPTOR_BYTES]; /* bit k = bit (k % 8) of byte k / 8 */
    } keypoint;
    struct {
      uint32_t frame;      /* camera frame number */
      uint32_t keypoints;  /* keypoint records before this one */
      uint32_t corners;    /* FAST corners in the cells */
      uint32_t full_cells; /* cells that dropped corners beyond per_cell */
      uint32_t dropped;    /* beyond MAX_KEYPOINTS */
      uint32_t lost;       /* record buffer full */
    } end;
  } u;
};
/* 48 bytes on the host and on the ARM (EABI aligns int64_t to 8). */
typedef char hoofr_record_is_48_bytes[sizeof(struct hoofr_record) == HOOFR_RECORD_BYTES ? 1 : -1];

#endif
