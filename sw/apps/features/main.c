/* Features per frame, by the FAST + BRIEF IP or by the CPU, as the
 * scenario's software.mapping.extract says (sim control's MAPPING).
 *
 * Both paths take the same settings (the IP's registers, whose reset values
 * are the scenario's ips.fast_brief) and the VDMA writes every frame into one
 * of three buffers in both. hw: the IP's list of each frame comes through the
 * AXI DMA's S2MM channel (simple mode, two list buffers in turn, re-armed at
 * each IOC interrupt). sw: the CPU extracts the features of each frame the
 * VDMA wrote. Each list goes to the platform through sim control's report
 * registers (frames.csv, run.dump_features). A frame buffer overwritten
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
#include "simctrl/regs.h"
#include "trace.h"
#include "vdma.h"
#include "vdma/regs.h"

#define WIDTH 640u
#define HEIGHT 480u
#define FRAME_BUFFERS 3u
#define FRAME_BUFFER_BASE 0x08000000u
#define FRAME_BUFFER_SPACING 0x00080000u /* 512 KiB: a 300 KiB frame each */
#define LIST_BASE 0x09000000u            /* the IP's lists, two in turn */
#define LIST_SPACING 0x00200000u         /* 2 MiB: 65536 records of 24 bytes */
#define SW_LIST 0x09400000u
#define SW_SCRATCH 0x09600000u /* WIDTH x HEIGHT 16-bit scores */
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
  const int software = (MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_MAPPING) & SIMCTRL_MAPPING_EXTRACT_SW) != 0;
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

  static const uint32_t buffers[FRAME_BUFFERS] = {FRAME_BUFFER_BASE,
                                                  FRAME_BUFFER_BASE + FRAME_BUFFER_SPACING,
                                                  FRAME_BUFFER_BASE + 2 * FRAME_BUFFER_SPACING};
  const struct vdma_s2mm_config capture = {buffers, FRAME_BUFFERS, WIDTH, HEIGHT, WIDTH, 1, 1, 1};
  capture_start_frames(&capture);
  if (!software) CAPTURE_START_LISTS(LIST_BASE, capacity, &config, FAST_BRIEF_CONTROL_IRQ_OVERFLOW);

  for (unsigned k = 0;; ++k) {
    unsigned frame = k, count = 0, dropped = 0;
    uint32_t list = SW_LIST;
    if (!software) {
      trace_begin(1, "wait for the IP's list");
      wait_for_interrupt_count(&lists_done, (int)k + 1, WAKEUPS);
      trace_end(1);
      list = LIST_BASE + (k % 2) * LIST_SPACING;
      const struct fast_brief_record* end = fast_brief_list_end(list);
      fast_brief_arm(LIST_BASE + ((k + 1) % 2) * LIST_SPACING, capacity);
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
          (const uint8_t*)(uintptr_t)buffers[k % FRAME_BUFFERS], WIDTH, HEIGHT, WIDTH, &config,
          (uint16_t*)(uintptr_t)SW_SCRATCH, (struct fast_brief_record*)(uintptr_t)SW_LIST);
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
