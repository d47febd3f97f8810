/* The line-statistics IP, the example of how an IP is added (ip/README.md):
 * it takes the camera's grey stream and writes, for every line, a 16-byte
 * record of its minimum, maximum and sum into DDR through its own AXI
 * master, into a ring of RING frames from BASE. Plain C, as every regs.h. */
#ifndef SLAMVP_LINE_STATS_REGS_H
#define SLAMVP_LINE_STATS_REGS_H

#include <stdint.h>

#define LINE_STATS_ID 0x00u
#define LINE_STATS_CONTROL 0x04u
#define LINE_STATS_BASE 0x08u
#define LINE_STATS_RECORDS 0x0Cu
#define LINE_STATS_IRQ_STATUS 0x10u

#define LINE_STATS_ID_VALUE 0x4C535431u /* "LST1" */
#define LINE_STATS_CONTROL_ENABLE (1u << 0)
#define LINE_STATS_CONTROL_IRQ_FRAME (1u << 1)
#define LINE_STATS_IRQ_FRAME (1u << 0)

#define LINE_STATS_REGISTERS(R)                                                                   \
  R(ID, LINE_STATS_ID, 1, 0, RO, LINE_STATS_ID_VALUE, 0, "reads LINE_STATS_ID_VALUE")             \
  R(CONTROL, LINE_STATS_CONTROL, 1, 0, RW, LINE_STATS_CONTROL_ENABLE, 0x3u,                       \
    "ENABLE, IRQ_FRAME (taken at a frame's start)")                                               \
  R(BASE, LINE_STATS_BASE, 1, 0, RW, 0, 0xFFFFFFF0u, "DDR address of the ring (16-byte aligned)") \
  R(RECORDS, LINE_STATS_RECORDS, 1, 0, RO, 0, 0, "records whose write has been answered")         \
  R(IRQ_STATUS, LINE_STATS_IRQ_STATUS, 1, 0, W1C, 0, LINE_STATS_IRQ_FRAME,                        \
    "IRQ_FRAME: a frame's last record is in memory")

/* A line's record; record (frame % RING) x height + line of the ring. */
struct line_stats_record {
  uint32_t frame;
  uint16_t line;
  uint8_t min, max;
  uint32_t sum; /* of the line's pixels */
  uint32_t pixels;
};
typedef char line_stats_record_is_16_bytes[sizeof(struct line_stats_record) == 16 ? 1 : -1];

#endif
