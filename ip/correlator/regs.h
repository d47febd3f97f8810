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

#endif
