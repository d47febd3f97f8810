/* FAST + BRIEF extractor IP (seed 001): its AXI4-Lite registers and the
 * records it sends on its AXI4-Stream output (into the AXI DMA's S2MM
 * channel). Shared by the model (ip/fast_brief/model.h) and the firmware
 * driver (sw/drivers/fast_brief.h); plain C. */
#ifndef FAST_BRIEF_REGS_H
#define FAST_BRIEF_REGS_H

#include <stdint.h>

#define FAST_BRIEF_ID 0x00u           /* read: FAST_BRIEF_ID_VALUE */
#define FAST_BRIEF_CONTROL 0x04u      /* enable, NMS, interrupt enables */
#define FAST_BRIEF_THRESHOLD 0x08u    /* 7:0: the FAST threshold t */
#define FAST_BRIEF_MAX_FEATURES 0x0Cu /* 15:0: features sent per frame at most */
#define FAST_BRIEF_STATUS 0x10u       /* read only */
#define FAST_BRIEF_FEATURES 0x14u     /* read: features sent in the last frame */
#define FAST_BRIEF_DROPPED 0x18u      /* read: features beyond MAX_FEATURES in the last frame */
#define FAST_BRIEF_LOST 0x1Cu         /* read: features lost to a full output FIFO, last frame */
#define FAST_BRIEF_FRAME_ID 0x20u     /* read: camera frame number of the last frame */
#define FAST_BRIEF_IRQ_STATUS 0x24u   /* interrupt bits; write 1 to clear */
#define FAST_BRIEF_FRAMES 0x28u       /* read: frames processed since reset */

#define FAST_BRIEF_ID_VALUE 0x46425231u /* "FBR1" */

/* CONTROL. ENABLE, NMS, THRESHOLD and MAX_FEATURES are taken at a frame's
 * start: a frame begins when the stream's start of frame comes while
 * ENABLE is set, and changes apply from the next one. */
#define FAST_BRIEF_CONTROL_ENABLE (1u << 0)
#define FAST_BRIEF_CONTROL_NMS (1u << 1)
#define FAST_BRIEF_CONTROL_IRQ_FRAME (1u << 8)    /* interrupt at each frame's end record */
#define FAST_BRIEF_CONTROL_IRQ_OVERFLOW (1u << 9) /* interrupt at a frame's first drop */

/* STATUS */
#define FAST_BRIEF_STATUS_BUSY (1u << 0)     /* a frame is being processed */
#define FAST_BRIEF_STATUS_OVERFLOW (1u << 1) /* the last frame found more than MAX_FEATURES */
#define FAST_BRIEF_STATUS_LOST (1u << 2)     /* the last frame lost features to a full FIFO */
#define FAST_BRIEF_STATUS_SKIPPED                                \
  (1u << 3) /* the last start of frame found no room for a list: \
               that frame was not processed */

/* IRQ_STATUS */
#define FAST_BRIEF_IRQ_FRAME (1u << 0)
#define FAST_BRIEF_IRQ_OVERFLOW (1u << 1)

#define FAST_BRIEF_CONTROL_BITS                                                        \
  (FAST_BRIEF_CONTROL_ENABLE | FAST_BRIEF_CONTROL_NMS | FAST_BRIEF_CONTROL_IRQ_FRAME | \
   FAST_BRIEF_CONTROL_IRQ_OVERFLOW)

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). CONTROL.NMS,
 * THRESHOLD and MAX_FEATURES reset to ips.fast_brief's nms, threshold and
 * max_features. */
#define FAST_BRIEF_REGISTERS(R)                                                              \
  R(ID, FAST_BRIEF_ID, 1, 0, RO, FAST_BRIEF_ID_VALUE, 0, "\"FBR1\"")                         \
  R(CONTROL, FAST_BRIEF_CONTROL, 1, 0, RW, 0, FAST_BRIEF_CONTROL_BITS,                       \
    "ENABLE, NMS, IRQ_FRAME, IRQ_OVERFLOW (taken at a frame's start)")                       \
  R(THRESHOLD, FAST_BRIEF_THRESHOLD, 1, 0, RW, 0, 0xFFu, "the FAST threshold t")             \
  R(MAX_FEATURES, FAST_BRIEF_MAX_FEATURES, 1, 0, RW, 0, 0xFFFFu, "features sent per frame")  \
  R(STATUS, FAST_BRIEF_STATUS, 1, 0, RO, 0, 0, "BUSY, OVERFLOW, LOST, SKIPPED")              \
  R(FEATURES, FAST_BRIEF_FEATURES, 1, 0, RO, 0, 0, "features sent in the last frame")        \
  R(DROPPED, FAST_BRIEF_DROPPED, 1, 0, RO, 0, 0, "beyond MAX_FEATURES in the last frame")    \
  R(LOST, FAST_BRIEF_LOST, 1, 0, RO, 0, 0, "lost to a full output FIFO in the last frame")   \
  R(FRAME_ID, FAST_BRIEF_FRAME_ID, 1, 0, RO, 0, 0, "camera frame number of the last frame")  \
  R(IRQ_STATUS, FAST_BRIEF_IRQ_STATUS, 1, 0, W1C, 0, 0xFFFFFFFFu, "IRQ_FRAME, IRQ_OVERFLOW") \
  R(FRAMES, FAST_BRIEF_FRAMES, 1, 0, RO, 0, 0, "frames processed since reset")

/* The output stream: one packet per frame, a 24-byte record per feature in
 * raster order, then an end record that carries tlast. Little-endian. */
#define FAST_BRIEF_RECORD_BYTES 24u
#define FAST_BRIEF_KIND_FEATURE 0u
#define FAST_BRIEF_KIND_END 1u
/* End-record flags */
#define FAST_BRIEF_END_OVERFLOW (1u << 0) /* features were dropped (MAX_FEATURES) */
#define FAST_BRIEF_END_LOST (1u << 1)     /* features were lost (output FIFO full) */

struct fast_brief_record {
  uint16_t x, y;  /* feature: its pixel; end record: 0xFFFF, 0xFFFF */
  uint8_t score;  /* feature: FAST score (largest threshold keeping the corner) */
  uint8_t kind;   /* FAST_BRIEF_KIND_* */
  uint16_t flags; /* end record: FAST_BRIEF_END_* */
  union {
    uint8_t descriptor[16]; /* feature: BRIEF-128, bit m = bit (m % 8) of byte m / 8 */
    struct {
      uint32_t frame;    /* camera frame number */
      uint32_t features; /* feature records before this one */
      uint32_t dropped;  /* beyond MAX_FEATURES */
      uint32_t lost;     /* output FIFO full */
    } end;
  } u;
};

#endif
