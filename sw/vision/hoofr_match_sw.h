/* The HOOFR matcher on the CPU: the same matching as the HOOFR matcher IP
 * (ip/hoofr_match/README.md), result for result, and the cell index both
 * take. Plain C; the host builds it too (tests/unit/test_hoofr_sw.cpp). */
#ifndef SLAMVP_VISION_HOOFR_MATCH_SW_H
#define SLAMVP_VISION_HOOFR_MATCH_SW_H

#include <stdint.h>

#include "hoofr_extract/regs.h"
#include "hoofr_match/regs.h"

/* The cell index of `count` records in cell order: cells + 1 offsets (cell
 * c holds index[c] .. index[c + 1] - 1). Returns -1 (and writes nothing
 * past index[0]) when a record's cell is out of range or out of order,
 * else 0. */
int hoofr_cell_index(const struct hoofr_record* records, unsigned count, unsigned cells,
                     uint16_t* index);

/* Matches each query (the previous frame's records) against the candidates
 * (the current frame's) in the 3 x 3 cells around its cell; one result per
 * query into `out`. Returns the candidate comparisons made. */
uint32_t hoofr_match_sw(const struct hoofr_record* queries, const uint16_t* query_index,
                        const struct hoofr_record* candidates, const uint16_t* candidate_index,
                        unsigned cells_x, unsigned cells_y, struct hoofr_match_result* out);

#endif
