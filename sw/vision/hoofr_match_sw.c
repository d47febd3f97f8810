#include "hoofr_match_sw.h"

#include <string.h>
#if defined(__ARM_NEON)
#include <arm_neon.h>
#endif

int hoofr_cell_index(const struct hoofr_record* records, unsigned count, unsigned cells,
                     uint16_t* index) {
  unsigned cell = 0;
  index[0] = 0;
  for (unsigned i = 0; i < count; ++i) {
    const unsigned c = records[i].cell;
    if (c >= cells || c < cell) return -1;
    while (cell < c) index[++cell] = (uint16_t)i;
  }
  while (cell < cells) index[++cell] = (uint16_t)count;
  return 0;
}

/* The Hamming distance of two 256-bit descriptors: NEON's per-byte
 * popcount on the ARM (two 128-bit XORs, VCNT, pairwise sums), 64-bit
 * popcounts elsewhere. */
#if defined(__ARM_NEON)
static unsigned distance(const uint8_t* a, const uint8_t* b) {
  const uint8x16_t low = veorq_u8(vld1q_u8(a), vld1q_u8(b));
  const uint8x16_t high = veorq_u8(vld1q_u8(a + 16), vld1q_u8(b + 16));
  const uint8x16_t bits = vaddq_u8(vcntq_u8(low), vcntq_u8(high)); /* at most 16 a byte */
  const uint64x2_t sums = vpaddlq_u32(vpaddlq_u16(vpaddlq_u8(bits)));
  return (unsigned)(vgetq_lane_u64(sums, 0) + vgetq_lane_u64(sums, 1));
}
#else
static unsigned distance(const uint8_t* a, const uint8_t* b) {
  unsigned bits = 0;
  for (unsigned k = 0; k < HOOFR_DESCRIPTOR_BYTES; k += 8) {
    uint64_t x, y;
    memcpy(&x, a + k, 8);
    memcpy(&y, b + k, 8);
    bits += (unsigned)__builtin_popcountll(x ^ y);
  }
  return bits;
}
#endif

uint32_t hoofr_match_sw(const struct hoofr_record* queries, const uint16_t* query_index,
                        const struct hoofr_record* candidates, const uint16_t* candidate_index,
                        unsigned cells_x, unsigned cells_y, struct hoofr_match_result* out) {
  uint32_t comparisons = 0;
  for (unsigned cell = 0; cell < cells_x * cells_y; ++cell) {
    const int qx = (int)(cell % cells_x), qy = (int)(cell / cells_x);
    for (unsigned q = query_index[cell]; q < query_index[cell + 1]; ++q) {
      const uint8_t* d = queries[q].u.keypoint.descriptor;
      unsigned best = HOOFR_MATCH_NONE, second = HOOFR_MATCH_NONE, best_index = HOOFR_MATCH_NONE,
               seen = 0;
      /* The 3 x 3 cells in raster order, each cell's candidates in order:
       * a new best pushes the old best to second. */
      for (int y = qy - 1; y <= qy + 1; ++y) {
        if (y < 0 || y >= (int)cells_y) continue;
        for (int x = qx - 1; x <= qx + 1; ++x) {
          if (x < 0 || x >= (int)cells_x) continue;
          const unsigned c = (unsigned)y * cells_x + (unsigned)x;
          for (unsigned k = candidate_index[c]; k < candidate_index[c + 1]; ++k) {
            const unsigned dist = distance(d, candidates[k].u.keypoint.descriptor);
            ++seen;
            if (dist < best) {
              second = best;
              best = dist;
              best_index = k;
            } else if (dist < second) {
              second = dist;
            }
          }
        }
      }
      out[q].best_index = (uint16_t)best_index;
      out[q].best_distance = (uint16_t)best;
      out[q].second_distance = (uint16_t)second;
      out[q].candidates = (uint16_t)seen;
      comparisons += seen;
    }
  }
  return comparisons;
}
