/* The camera through the VDMA: three frame buffers in DDR (the camera's
 * size, sim control's PLATFORM registers) written in turn, a frame-count interrupt per frame. The
 * firmware counts frames by interrupt, notes which buffer each went to and when (global timer),
 * then stops the VDMA and checks its status. Results in `camera_frames_results`. */
#include <stdint.h>
#include <stdio.h>

#include "gic.h"
#include "memory_map.h"
#include "needs.h"
#include "platform.h"
#include "results.h"
#include "timer.h"
#include "trace.h"
#include "vdma.h"
#include "vdma/regs.h"

SLAMVP_NEEDS("vdma");

#define BUFFERS 3u

struct camera_frames_results camera_frames_results;
static volatile int all_frames;

static void on_vdma(unsigned id) {
  (void)id;
  const uint32_t status = vdma_s2mm_status();
  vdma_s2mm_clear(status & (VDMA_SR_FRMCNT_IRQ | VDMA_SR_ERR_IRQ));
  struct camera_frames_results* r = &camera_frames_results;
  if ((status & VDMA_SR_FRMCNT_IRQ) && r->frames < CAMERA_FRAMES_COUNT) {
    r->buffer[r->frames] = vdma_s2mm_current_buffer();
    r->done_ticks[r->frames] = (uint32_t)timer_now();
    trace_instant(10 + r->frames, "frame done");
    if (++r->frames == CAMERA_FRAMES_COUNT) all_frames = 1;
  }
}

int main(void) {
  struct camera_frames_results* r = &camera_frames_results;
  const struct platform_camera camera = platform_camera("camera_frames");
  const uint32_t line_bytes = camera.width * camera.bytes_per_pixel;
  static uint32_t buffers[BUFFERS];
  for (unsigned i = 0; i < BUFFERS; ++i)
    buffers[i] = platform_alloc(line_bytes * camera.height, 4096, "a frame buffer");
  timer_start();
  gic_init();
  gic_register(SLAMVP_IRQ_VDMA, on_vdma, 0x80);
  gic_enable(SLAMVP_IRQ_VDMA);
  irq_enable();
  r->version = vdma_version();
  vdma_reset();
  const struct vdma_s2mm_config config = {buffers,    BUFFERS, line_bytes, camera.height,
                                          line_bytes, 1,       1,          1};
  trace_begin(1, "capture");
  vdma_s2mm_start(&config);
  wait_for_interrupt_flag(&all_frames, 1000000u);
  vdma_s2mm_stop();
  trace_end(1);
  r->status = vdma_s2mm_status();

  int ok = r->frames == CAMERA_FRAMES_COUNT;
  for (unsigned i = 0; i < r->frames; ++i) ok = ok && r->buffer[i] == i % BUFFERS;
  const uint32_t errors = r->status & 0x0000FFF0u & ~(VDMA_SR_FRMCNT_IRQ | VDMA_SR_ERR_IRQ);
  ok = ok && errors == 0;
  printf("camera_frames: frames=%u buffers=", (unsigned)r->frames);
  for (unsigned i = 0; i < r->frames; ++i) printf("%s%u", i ? "," : "", (unsigned)r->buffer[i]);
  printf(" period_ticks=%u status=0x%08x %s\n",
         (unsigned)(r->frames > 1 ? r->done_ticks[1] - r->done_ticks[0] : 0), (unsigned)r->status,
         ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
