/* Features per frame, by the FAST + BRIEF IP or by the CPU, as the
 * scenario's software.mapping.extract says (sim control's MAPPING).
 *
 * Both paths take the same settings (the IP's registers, whose reset values
 * are the scenario's ips.fast_brief) and the VDMA writes every frame into one
 * of three buffers in both. hw: the IP's list of each frame comes through the
 * AXI DMA's S2MM channel (simple mode, two list buffers in turn, re-armed at
 * each IOC interrupt). sw: the CPU extracts the features of each frame the
 * VDMA wrote. Each list goes to the platform through sim control's report
 * registers (frames.csv, run.dump_features). The frame size is the
 * platform's (sim control's PLATFORM registers); every buffer is sized from
 * it and from max_features and taken from the platform's buffer memory. A
 * frame buffer overwritten
 * before the CPU is done with it, a missing frame or a malformed list ends the
 * run with exit code 1. Runs until the platform stops it (run.frames). */
#include <stdint.h>
#include <stdio.h>

#include "capture.h"
#include "dma.h"
#include "fast_brief.h"
#include "fast_brief_sw.h"
#include "gic.h"
#include "mmio.h"
#include "needs.h"
#include "platform.h"
#include "simctrl/regs.h"
#include "trace.h"
#include "vdma.h"
#include "vdma/regs.h"

SLAMVP_NEEDS("vdma");
SLAMVP_NEEDS("fast_brief"); /* its registers hold the settings of both paths */
SLAMVP_NEEDS_WHEN("dma", "extract", "hw");

#define FRAME_BUFFERS 3u
#define LISTS 2u /* the IP's lists, in turn */
#define WAKEUPS 100000000u

static volatile int vdma_frames, lists_done, dma_errors, overflows;

CAPTURE_VDMA_HANDLER(on_vdma, vdma_frames)

static void on_dma(unsigned id) {
  (void)id;
  const uint32_t status = capture_list_interrupt();
  if (status & DMA_SR_IOC_IRQ) ++lists_done;
  if (status & DMA_SR_ERR_IRQ) ++dma_errors;
}

static void on_fast_brief(unsigned id) {
  (void)id;
  const uint32_t status = fast_brief_irq_status();
  fast_brief_clear_irq(status);
  if (status & FAST_BRIEF_IRQ_OVERFLOW) ++overflows;
}

static void report(unsigned frame, uint32_t list, unsigned count) {
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_FRAME) = frame;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_ADDRESS) = list;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_COUNT) = count;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_COMMIT) = SIMCTRL_REPORT_FEATURES;
  /* The frame's processing ends with its list handed over. */
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_FRAME) = frame;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_FRAME_MATCHES) = 0;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_FRAME_DONE) = 1;
}

int main(void) {
  const int software =
      (MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_MAPPING) & SIMCTRL_MAPPING_EXTRACT_SW) != 0;
  if (!fast_brief_present()) {
    printf("features: no FAST + BRIEF IP at 0x%08x\n", (unsigned)SLAMVP_FAST_BRIEF_BASE);
    return 1;
  }
  struct fast_brief_config config;
  fast_brief_read_config(&config);
  const unsigned capacity = config.max_features + 1; /* records, with the end record */
  printf("features: extraction on the %s, threshold %u, nms %d, max_features %u\n",
         software ? "CPU" : "IP", config.threshold, config.nms, config.max_features);

  gic_init();
  gic_register(SLAMVP_IRQ_VDMA, on_vdma, 0x80);
  gic_register(SLAMVP_IRQ_AXI_DMA_2, on_dma, 0x80);
  gic_register(SLAMVP_IRQ_FAST_BRIEF, on_fast_brief, 0x80);
  gic_enable(SLAMVP_IRQ_VDMA);
  gic_enable(SLAMVP_IRQ_AXI_DMA_2);
  gic_enable(SLAMVP_IRQ_FAST_BRIEF);
  irq_enable();

  const struct platform_camera camera = platform_camera("features");
  const uint32_t line_bytes = camera.width * camera.bytes_per_pixel;
  static uint32_t buffers[FRAME_BUFFERS];
  for (unsigned i = 0; i < FRAME_BUFFERS; ++i)
    buffers[i] = platform_alloc(line_bytes * camera.height, 4096, "a frame buffer");
  const uint32_t list_bytes = capacity * FAST_BRIEF_RECORD_BYTES;
  uint32_t lists[LISTS], sw_list = 0;
  uint16_t* scores = 0;
  if (software) {
    sw_list = platform_alloc(list_bytes, 64, "the CPU's feature list");
    scores = (uint16_t*)(uintptr_t)platform_alloc(camera.width * camera.height * 2u, 64,
                                                  "the CPU's FAST scores");
  } else {
    for (unsigned i = 0; i < LISTS; ++i)
      lists[i] = platform_alloc(list_bytes, 64, "a feature list");
  }
  const struct vdma_s2mm_config capture = {
      buffers, FRAME_BUFFERS, line_bytes, camera.height, line_bytes, 1, 1, 1};
  capture_start_frames(&capture);
  if (!software) CAPTURE_START_LISTS(lists[0], capacity, &config, FAST_BRIEF_CONTROL_IRQ_OVERFLOW);

  for (unsigned k = 0;; ++k) {
    unsigned frame = k, count = 0, dropped = 0;
    uint32_t list = sw_list;
    if (!software) {
      trace_begin(1, "wait for the IP's list");
      wait_for_interrupt_count(&lists_done, (int)k + 1, WAKEUPS);
      trace_end(1);
      list = lists[k % LISTS];
      const struct fast_brief_record* end = fast_brief_list_end(list);
      fast_brief_arm(lists[(k + 1) % LISTS], capacity);
      if (dma_errors || !end) {
        printf("features: list %u: no end record (DMA status 0x%08x)\n", k,
               (unsigned)dma_status(DMA_CHANNEL_S2MM));
        return 1;
      }
      frame = end->u.end.frame;
      count = end->u.end.features;
      dropped = end->u.end.dropped + end->u.end.lost;
      if (frame != k) {
        printf("features: list %u is of camera frame %u: a frame was missed\n", k, frame);
        return 1;
      }
    } else {
      trace_begin(1, "wait for the frame");
      wait_for_interrupt_count(&vdma_frames, (int)k + 1, WAKEUPS);
      trace_end(1);
      trace_begin(2, "extract (CPU)");
      const struct fast_brief_sw_result r = fast_brief_sw_extract(
          (const uint8_t*)(uintptr_t)buffers[k % FRAME_BUFFERS], camera.width, camera.height,
          line_bytes, &config, scores, (struct fast_brief_record*)(uintptr_t)sw_list);
      trace_end(2);
      /* Frame k + 3 goes into frame k's buffer once frame k + 2 is done. */
      if (vdma_frames > (int)(k + FRAME_BUFFERS - 1)) {
        printf("features: frame %u was overwritten before its extraction ended\n", k);
        return 1;
      }
      count = r.features;
      dropped = r.dropped;
    }
    trace_begin(3, "report");
    report(frame, list, count);
    trace_end(3);
    printf("frame %u: %u features", frame, count);
    if (dropped) printf(" (%u dropped)", dropped);
    printf("\n");
  }
}
