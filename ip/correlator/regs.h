/* BRIEF correlator IP (seed 001): its AXI4-Lite registers. N cores match
 * the BRIEF descriptor of every pixel of the camera stream against the
 * descriptors of up to CORR_MAX_SLOTS slots, each in its search window.
 * Shared by the model (ip/correlator/model.h) and the firmware driver
 * (sw/drivers/correlator.h); plain C. */
#ifndef CORRELATOR_REGS_H
#define CORRELATOR_REGS_H

#define CORR_ID 0x00u         /* read: CORR_ID_VALUE */
#define CORR_CONTROL 0x04u    /* ARM, interrupt enable */
#define CORR_STATUS 0x08u     /* read only */
#define CORR_CORES 0x0Cu      /* read: N, the correlator cores */
#define CORR_FRAME_ID 0x10u   /* read: camera frame of the results */
#define CORR_IRQ_STATUS 0x14u /* DONE; write 1 to clear */
#define CORR_ACTIVE 0x18u     /* read: slots served in the frame of the results */

#define CORR_ID_VALUE 0x434F5231u /* "COR1" */
#define CORR_MAX_SLOTS 64u

/* CONTROL */
#define CORR_CONTROL_ARM                                                 \
  (1u << 0) /* write 1: the enabled slots are taken at the next start of \
               frame (reads 1 until then) */
#define CORR_CONTROL_IRQ_DONE (1u << 8) /* interrupt when every served slot has its result */

/* STATUS */
#define CORR_STATUS_ARMED (1u << 0)       /* waiting for the next start of frame */
#define CORR_STATUS_BUSY (1u << 1)        /* a frame's windows are being searched */
#define CORR_STATUS_DONE (1u << 2)        /* every served slot of the last frame has its result */
#define CORR_STATUS_UNSCHEDULED (1u << 3) /* some enabled slots found no free core */

/* IRQ_STATUS */
#define CORR_IRQ_DONE (1u << 0)

/* Slot s at CORR_SLOT(s): loaded between frames, taken at ARM's frame. */
#define CORR_SLOT(s) (0x100u + 0x40u * (s))
#define CORR_SLOT_DESCRIPTOR(k) (0x00u + 4u * (k)) /* k = 0..3: descriptor bytes 4k .. 4k + 3 */
#define CORR_SLOT_TOP_LEFT 0x10u     /* x0 15:0, y0 31:16 (signed: a window may start outside) */
#define CORR_SLOT_BOTTOM_RIGHT 0x14u /* x1 15:0, y1 31:16, inclusive */
#define CORR_SLOT_CONTROL 0x18u      /* bit 0: enable */
#define CORR_SLOT_RESULT 0x20u       /* read: distance 7:0, VALID bit 31 */
#define CORR_SLOT_RESULT_XY 0x24u    /* read: x 15:0, y 31:16 of the best match */
#define CORR_SLOT_CORE 0x28u         /* read: the core that served it, 0xFF: none */

#define CORR_SLOT_ENABLE (1u << 0)
#define CORR_RESULT_VALID (1u << 31)
#define CORR_NO_CORE 0xFFu

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). The slot
 * registers are arrays of CORR_MAX_SLOTS, one element per slot. CORES resets
 * to ips.correlator.n. */
#define CORR_SLOT_REGISTER(R, NAME, reg, access, mask, meaning) \
  R(SLOT_##NAME, CORR_SLOT(0) + (reg), CORR_MAX_SLOTS, 0x40u, access, 0, mask, meaning)
#define CORR_REGISTERS(R)                                                                          \
  R(ID, CORR_ID, 1, 0, RO, CORR_ID_VALUE, 0, "\"COR1\"")                                           \
  R(CONTROL, CORR_CONTROL, 1, 0, RW, 0, CORR_CONTROL_IRQ_DONE,                                     \
    "write ARM: take the enabled slots at the next frame (reads 1 until then); IRQ_DONE")          \
  R(STATUS, CORR_STATUS, 1, 0, RO, 0, 0, "ARMED, BUSY, DONE, UNSCHEDULED")                         \
  R(CORES, CORR_CORES, 1, 0, RO, 0, 0, "N, the correlator cores")                                  \
  R(FRAME_ID, CORR_FRAME_ID, 1, 0, RO, 0, 0, "camera frame of the results")                        \
  R(IRQ_STATUS, CORR_IRQ_STATUS, 1, 0, W1C, 0, 0xFFFFFFFFu, "DONE")                                \
  R(ACTIVE, CORR_ACTIVE, 1, 0, RO, 0, 0, "slots served in the frame of the results")               \
  CORR_SLOT_REGISTER(R, DESCRIPTOR0, CORR_SLOT_DESCRIPTOR(0), RW, 0xFFFFFFFFu, "bytes 0-3")        \
  CORR_SLOT_REGISTER(R, DESCRIPTOR1, CORR_SLOT_DESCRIPTOR(1), RW, 0xFFFFFFFFu, "bytes 4-7")        \
  CORR_SLOT_REGISTER(R, DESCRIPTOR2, CORR_SLOT_DESCRIPTOR(2), RW, 0xFFFFFFFFu, "bytes 8-11")       \
  CORR_SLOT_REGISTER(R, DESCRIPTOR3, CORR_SLOT_DESCRIPTOR(3), RW, 0xFFFFFFFFu, "bytes 12-15")      \
  CORR_SLOT_REGISTER(R, TOP_LEFT, CORR_SLOT_TOP_LEFT, RW, 0xFFFFFFFFu, "window x0 15:0, y0 31:16") \
  CORR_SLOT_REGISTER(R, BOTTOM_RIGHT, CORR_SLOT_BOTTOM_RIGHT, RW, 0xFFFFFFFFu,                     \
                     "window x1 15:0, y1 31:16 (inclusive)")                                       \
  CORR_SLOT_REGISTER(R, CONTROL, CORR_SLOT_CONTROL, RW, CORR_SLOT_ENABLE, "bit 0: enable")         \
  CORR_SLOT_REGISTER(R, RESULT, CORR_SLOT_RESULT, RO, 0, "distance 7:0, VALID 31 (once ready)")    \
  CORR_SLOT_REGISTER(R, RESULT_XY, CORR_SLOT_RESULT_XY, RO, 0, "best match x 15:0, y 31:16")       \
  CORR_SLOT_REGISTER(R, CORE, CORR_SLOT_CORE, RO, 0, "the core that served it (0xFF: none)")

#endif
