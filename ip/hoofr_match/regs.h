/* HOOFR matcher IP (seed 000): its AXI4-Lite registers and the tables it
 * reads and writes over its AXI master. Shared by the model
 * (ip/hoofr_match/model.h), the firmware driver (sw/drivers/hoofr_match.h)
 * and the software twin; plain C.
 *
 * One command matches the keypoints of the previous frame (the queries)
 * against those of the current frame (the candidates): both are tables of
 * the extractor's 48-byte records (ip/hoofr_extract/regs.h) in cell order,
 * each with a cell index of cells + 1 16-bit offsets (cell c holds records
 * index[c] .. index[c + 1] - 1; index[cells] = count). The results, one
 * 8-byte struct hoofr_match_result per query in query order, go to RESULTS. */
#ifndef HOOFR_MATCH_REGS_H
#define HOOFR_MATCH_REGS_H

#include <stdint.h>

#define HOOFR_MATCH_ID 0x00u      /* read: HOOFR_MATCH_ID_VALUE */
#define HOOFR_MATCH_CONTROL 0x04u /* START, interrupt enable */
#define HOOFR_MATCH_STATUS 0x08u  /* read only */
#define HOOFR_MATCH_ERROR 0x0Cu   /* read: why the last command failed (HOOFR_MATCH_ERROR_*) */
#define HOOFR_MATCH_ERROR_ADDRESS 0x10u   /* read: the address (or cell row) it failed at */
#define HOOFR_MATCH_IRQ_STATUS 0x14u      /* DONE, ERROR; write 1 to clear */
#define HOOFR_MATCH_GRID 0x18u            /* cells_x 7:0, cells_y 15:8 */
#define HOOFR_MATCH_QUERY_TABLE 0x20u     /* address of the previous frame's records */
#define HOOFR_MATCH_QUERY_INDEX 0x24u     /* address of their cell index */
#define HOOFR_MATCH_QUERY_COUNT 0x28u     /* records, 0..65535 */
#define HOOFR_MATCH_CANDIDATE_TABLE 0x2Cu /* address of the current frame's records */
#define HOOFR_MATCH_CANDIDATE_INDEX 0x30u /* address of their cell index */
#define HOOFR_MATCH_CANDIDATE_COUNT 0x34u /* records, 0..65535 */
#define HOOFR_MATCH_RESULTS 0x38u         /* address of the results, 8 bytes per query */
#define HOOFR_MATCH_LANES 0x40u           /* read: matching lanes (ips.hoofr_match.lanes) */
#define HOOFR_MATCH_STAGING_BYTES 0x44u   /* read: the staging buffer's size */
#define HOOFR_MATCH_COMPARISONS 0x48u     /* read: candidate comparisons of the last command */
#define HOOFR_MATCH_PASSES 0x4Cu          /* read: staging passes of the last command */
#define HOOFR_MATCH_READ_CYCLES 0x50u     /* read: clocks of the last command spent reading */
#define HOOFR_MATCH_COMPARE_CYCLES 0x54u  /* read: clocks comparing */
#define HOOFR_MATCH_WRITE_CYCLES 0x58u    /* read: clocks writing results */
#define HOOFR_MATCH_COMMANDS 0x5Cu        /* read: commands completed since reset */

#define HOOFR_MATCH_ID_VALUE 0x484D5431u /* "HMT1" */

/* CONTROL */
#define HOOFR_MATCH_CONTROL_START (1u << 0)    /* write 1: run a command (ignored while BUSY) */
#define HOOFR_MATCH_CONTROL_IRQ_DONE (1u << 8) /* interrupt when a command ends (done or error) */

/* STATUS */
#define HOOFR_MATCH_STATUS_BUSY (1u << 0)  /* a command is running */
#define HOOFR_MATCH_STATUS_DONE (1u << 1)  /* the last command wrote all its results */
#define HOOFR_MATCH_STATUS_ERROR (1u << 2) /* the last command stopped: ERROR says why */

/* IRQ_STATUS */
#define HOOFR_MATCH_IRQ_DONE (1u << 0)
#define HOOFR_MATCH_IRQ_ERROR (1u << 1)

/* ERROR */
#define HOOFR_MATCH_ERROR_NONE 0u
#define HOOFR_MATCH_ERROR_BUS 1u     /* a read or write was answered with an error: ERROR_ADDRESS */
#define HOOFR_MATCH_ERROR_INDEX 2u   /* an index entry out of order or not ending at its count */
#define HOOFR_MATCH_ERROR_STAGING 3u /* one cell row's queries and candidates exceed the staging \
                                      */
#define HOOFR_MATCH_ERROR_GRID 4u    /* GRID has no cells */

#define HOOFR_MATCH_GRID_VALUE(cells_x, cells_y) ((uint32_t)(cells_x) | ((uint32_t)(cells_y) << 8))

/* One result per query. No candidate: all four fields 0xFFFF except
 * candidates (0); one candidate: second_distance 0xFFFF. */
#define HOOFR_MATCH_RESULT_BYTES 8u
#define HOOFR_MATCH_NONE 0xFFFFu
struct hoofr_match_result {
  uint16_t best_index;      /* into the candidate table */
  uint16_t best_distance;   /* Hamming distance, 0..256 */
  uint16_t second_distance; /* the second-best candidate's (equal to best on a tie) */
  uint16_t candidates;      /* comparisons made for this query */
};

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). LANES and
 * STAGING_BYTES reset to ips.hoofr_match's lanes and staging. */
#define HOOFR_MATCH_REGISTERS(R)                                                                  \
  R(ID, HOOFR_MATCH_ID, 1, 0, RO, HOOFR_MATCH_ID_VALUE, 0, "\"HMT1\"")                            \
  R(CONTROL, HOOFR_MATCH_CONTROL, 1, 0, RW, 0, HOOFR_MATCH_CONTROL_IRQ_DONE,                      \
    "write START: run a command (ignored while busy); IRQ_DONE")                                  \
  R(STATUS, HOOFR_MATCH_STATUS, 1, 0, RO, 0, 0, "BUSY, DONE, ERROR")                              \
  R(ERROR, HOOFR_MATCH_ERROR, 1, 0, RO, 0, 0,                                                     \
    "why the last command stopped: BUS, INDEX, STAGING, GRID")                                    \
  R(ERROR_ADDRESS, HOOFR_MATCH_ERROR_ADDRESS, 1, 0, RO, 0, 0,                                     \
    "the address it stopped at (STAGING: the cell row)")                                          \
  R(IRQ_STATUS, HOOFR_MATCH_IRQ_STATUS, 1, 0, W1C, 0, 0xFFFFFFFFu, "DONE, ERROR")                 \
  R(GRID, HOOFR_MATCH_GRID, 1, 0, RW, 0, 0xFFFFu, "cells_x 7:0, cells_y 15:8")                    \
  R(QUERY_TABLE, HOOFR_MATCH_QUERY_TABLE, 1, 0, RW, 0, 0xFFFFFFF8u,                               \
    "the previous frame's records (8-byte aligned)")                                              \
  R(QUERY_INDEX, HOOFR_MATCH_QUERY_INDEX, 1, 0, RW, 0, 0xFFFFFFFEu, "their cell index")           \
  R(QUERY_COUNT, HOOFR_MATCH_QUERY_COUNT, 1, 0, RW, 0, 0xFFFFu, "their count")                    \
  R(CANDIDATE_TABLE, HOOFR_MATCH_CANDIDATE_TABLE, 1, 0, RW, 0, 0xFFFFFFF8u,                       \
    "the current frame's records (8-byte aligned)")                                               \
  R(CANDIDATE_INDEX, HOOFR_MATCH_CANDIDATE_INDEX, 1, 0, RW, 0, 0xFFFFFFFEu, "their cell index")   \
  R(CANDIDATE_COUNT, HOOFR_MATCH_CANDIDATE_COUNT, 1, 0, RW, 0, 0xFFFFu, "their count")            \
  R(RESULTS, HOOFR_MATCH_RESULTS, 1, 0, RW, 0, 0xFFFFFFF8u, "the results, 8 bytes per query")     \
  R(LANES, HOOFR_MATCH_LANES, 1, 0, RO, 0, 0, "matching lanes")                                   \
  R(STAGING_BYTES, HOOFR_MATCH_STAGING_BYTES, 1, 0, RO, 0, 0, "the staging buffer's bytes")       \
  R(COMPARISONS, HOOFR_MATCH_COMPARISONS, 1, 0, RO, 0, 0, "candidate comparisons, last command")  \
  R(PASSES, HOOFR_MATCH_PASSES, 1, 0, RO, 0, 0, "staging passes, last command")                   \
  R(READ_CYCLES, HOOFR_MATCH_READ_CYCLES, 1, 0, RO, 0, 0, "clocks reading, last command")         \
  R(COMPARE_CYCLES, HOOFR_MATCH_COMPARE_CYCLES, 1, 0, RO, 0, 0, "clocks comparing, last command") \
  R(WRITE_CYCLES, HOOFR_MATCH_WRITE_CYCLES, 1, 0, RO, 0, 0, "clocks writing, last command")       \
  R(COMMANDS, HOOFR_MATCH_COMMANDS, 1, 0, RO, 0, 0, "commands completed since reset")

#endif
