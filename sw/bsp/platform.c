#include "platform.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "memory_map.h"
#include "mmio.h"
#include "simctrl.h"
#include "simctrl/regs.h"

static uint32_t next_free, memory_end;

static uint32_t platform_register(unsigned n) {
  return MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_PLATFORM(n));
}

struct platform_camera platform_camera(const char* app) {
  struct platform_camera c;
  c.width = platform_register(SIMCTRL_PLATFORM_CAMERA_WIDTH);
  c.height = platform_register(SIMCTRL_PLATFORM_CAMERA_HEIGHT);
  c.fps_milli = platform_register(SIMCTRL_PLATFORM_CAMERA_FPS_MILLI);
  const uint32_t format = platform_register(SIMCTRL_PLATFORM_CAMERA_FORMAT);
  if (format != SIMCTRL_FORMAT_GREY8 || c.width == 0 || c.height == 0) {
    printf("%s: the camera's format %u (%ux%u) is not 8-bit grey\n", app, (unsigned)format, c.width,
           c.height);
    exit(1);
  }
  c.bytes_per_pixel = 1;
  return c;
}

struct platform_frame_store platform_frame_store(void) {
  struct platform_frame_store s;
  s.base = platform_register(SIMCTRL_PLATFORM_STORE_BASE);
  s.frames = platform_register(SIMCTRL_PLATFORM_STORE_FRAMES);
  s.line_stride = platform_register(SIMCTRL_PLATFORM_STORE_LINE_STRIDE);
  s.frame_stride = platform_register(SIMCTRL_PLATFORM_STORE_FRAME_STRIDE);
  return s;
}

struct platform_depth platform_depth(const char* app) {
  struct platform_depth d;
  const uint32_t format = platform_register(SIMCTRL_PLATFORM_DEPTH_FORMAT);
  d.units_per_metre = platform_register(SIMCTRL_PLATFORM_DEPTH_PER_METRE);
  if (format != SIMCTRL_FORMAT_DEPTH16 || d.units_per_metre == 0) {
    printf("%s: the platform has no 16-bit depth stream (format %u; platform.depth_vdma)\n", app,
           (unsigned)format);
    exit(1);
  }
  const struct platform_intrinsics k = platform_intrinsics(app);
  d.fx = k.fx;
  d.fy = k.fy;
  d.cx = k.cx;
  d.cy = k.cy;
  return d;
}

struct platform_intrinsics platform_intrinsics(const char* app) {
  struct platform_intrinsics k;
  k.fx = simctrl_read_double(SIMCTRL_PLATFORM(SIMCTRL_PLATFORM_FX_LO));
  k.fy = simctrl_read_double(SIMCTRL_PLATFORM(SIMCTRL_PLATFORM_FY_LO));
  k.cx = simctrl_read_double(SIMCTRL_PLATFORM(SIMCTRL_PLATFORM_CX_LO));
  k.cy = simctrl_read_double(SIMCTRL_PLATFORM(SIMCTRL_PLATFORM_CY_LO));
  if (!(k.fx > 0) || !(k.fy > 0)) {
    printf("%s: the camera's intrinsics are unknown (camera.source.intrinsics)\n", app);
    exit(1);
  }
  return k;
}

static void take_memory(void) {
  if (memory_end) return;
  next_free = platform_register(SIMCTRL_PLATFORM_BUFFER_BASE);
  memory_end = next_free + platform_register(SIMCTRL_PLATFORM_BUFFER_SIZE);
}

uint32_t platform_alloc(uint32_t bytes, uint32_t align, const char* what) {
  take_memory();
  const uint32_t start = (next_free + align - 1) & ~(align - 1);
  if (start < next_free || start > memory_end || memory_end - start < bytes) {
    printf("out of buffer memory: %s needs %u bytes, %u are left of [0x%08x, 0x%08x)\n", what,
           (unsigned)bytes, (unsigned)platform_memory_left(),
           (unsigned)platform_register(SIMCTRL_PLATFORM_BUFFER_BASE), (unsigned)memory_end);
    exit(1);
  }
  next_free = start + bytes;
  return start;
}

uint32_t platform_memory_left(void) {
  take_memory();
  return memory_end > next_free ? memory_end - next_free : 0;
}
