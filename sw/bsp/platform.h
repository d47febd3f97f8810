/* What the platform is, read from sim control's PLATFORM registers
 * (vp/periph/simctrl/regs.h): the camera's geometry as the VDMA receives it,
 * and the DDR the firmware may use for its buffers. No app has an image size
 * of its own; buffers are sized from the geometry and taken from that memory
 * in order, and a request it cannot meet ends the run saying which buffer
 * and both sizes. */
#ifndef SLAMVP_PLATFORM_H
#define SLAMVP_PLATFORM_H

#include <stdint.h>

struct platform_camera {
  unsigned width, height;   /* active pixels per line, lines per frame */
  unsigned bytes_per_pixel; /* 1: 8-bit grey */
  unsigned fps_milli;       /* frame rate in mHz */
};

/* The camera; ends the run (exit 1, a message) for a format it cannot take. */
struct platform_camera platform_camera(const char* app);

/* The camera's pinhole model, pixels. */
struct platform_intrinsics {
  double fx, fy, cx, cy;
};
/* Ends the run (exit 1, a message naming `app`) when the platform does not
 * know them (camera.source.intrinsics). */
struct platform_intrinsics platform_intrinsics(const char* app);

/* The camera's depth stream and model (an RGB-D camera). */
struct platform_depth {
  unsigned units_per_metre; /* 16-bit depth units per metre (TUM: 5000) */
  double fx, fy, cx, cy;    /* pinhole intrinsics, pixels */
};
/* Ends the run (exit 1, a message naming `app`) when the platform has no
 * 16-bit depth stream or does not know the camera's intrinsics. */
struct platform_depth platform_depth(const char* app);

/* camera.delivery: memory: the frame store, every frame of the run in DDR
 * (frame n at base + n * frame_stride, its line y line_stride further on),
 * sent to the vision IPs by the VDMA's read channel. frames 0: a live camera. */
struct platform_frame_store {
  uint32_t base;
  unsigned frames;
  uint32_t line_stride, frame_stride;
};
struct platform_frame_store platform_frame_store(void);

/* `bytes` of DDR aligned to `align` (a power of two) from the platform's
 * buffer memory, for `what` (named in the message when it does not fit). */
uint32_t platform_alloc(uint32_t bytes, uint32_t align, const char* what);

/* What is left of the buffer memory. */
uint32_t platform_memory_left(void);

#endif
