/* Memory stress for the cache model: a memcpy between two buffers larger
 * than the L2, then a strided read that touches one byte per cache line.
 * Each phase is timed with the global timer and is a named trace slice; the
 * figures go to the UART and to `memstress_results` for the host. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "timer.h"
#include "trace.h"

#define BUFFER_BYTES (512u << 10) /* each: together twice the 512 KiB L2 */
#define STRIDE_BYTES 32u          /* the L2's line: every read is a different line */

struct memstress_results {
  uint32_t bytes;
  uint32_t memcpy_ticks;
  uint32_t stride;
  uint32_t strided_reads;
  uint32_t strided_ticks;
  uint32_t strided_sum;
  uint32_t mismatches;
};

struct memstress_results memstress_results;

static uint32_t src[BUFFER_BYTES / 4] __attribute__((aligned(64)));
static uint32_t dst[BUFFER_BYTES / 4] __attribute__((aligned(64)));

int main(void) {
  struct memstress_results* r = &memstress_results;
  timer_start();
  for (uint32_t i = 0; i < BUFFER_BYTES / 4; ++i) src[i] = i * 2654435761u;

  trace_begin(1, "memcpy");
  const uint64_t t0 = timer_now();
  memcpy(dst, src, BUFFER_BYTES);
  const uint64_t t1 = timer_now();
  trace_end(1);

  uint32_t mismatches = 0;
  for (uint32_t i = 0; i < BUFFER_BYTES / 4; ++i) mismatches += dst[i] != i * 2654435761u;

  trace_begin(2, "strided");
  const volatile uint8_t* bytes = (const volatile uint8_t*)src;
  uint32_t sum = 0, reads = 0;
  const uint64_t t2 = timer_now();
  for (uint32_t offset = 0; offset < BUFFER_BYTES; offset += STRIDE_BYTES, ++reads)
    sum += bytes[offset];
  const uint64_t t3 = timer_now();
  trace_end(2);

  r->bytes = BUFFER_BYTES;
  r->memcpy_ticks = (uint32_t)(t1 - t0);
  r->stride = STRIDE_BYTES;
  r->strided_reads = reads;
  r->strided_ticks = (uint32_t)(t3 - t2);
  r->strided_sum = sum;
  r->mismatches = mismatches;
  printf("memstress: memcpy bytes=%u ticks=%u\n", (unsigned)r->bytes, (unsigned)r->memcpy_ticks);
  printf("memstress: strided reads=%u stride=%u ticks=%u\n", (unsigned)reads,
         (unsigned)STRIDE_BYTES, (unsigned)r->strided_ticks);
  printf("memstress: mismatches=%u\n", (unsigned)mismatches);
  return mismatches != 0;
}
