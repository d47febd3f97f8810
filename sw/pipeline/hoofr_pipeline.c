#include "hoofr_pipeline.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "capture.h"
#include "dma.h"
#include "gic.h"
#include "hoofr_extract_sw.h"
#include "hoofr_match_sw.h"
#include "simctrl.h"
#include "trace.h"
#include "vdma.h"
#include "vdma/regs.h"

#define WAKEUPS 100000000u

static volatile int vdma_frames, lists_done, dma_errors, overflows, matches_done;

CAPTURE_VDMA_HANDLER(on_vdma, vdma_frames)

static void on_dma(unsigned id) {
  (void)id;
  const uint32_t status = capture_list_interrupt();
  if (status & DMA_SR_IOC_IRQ) ++lists_done;
  if (status & DMA_SR_ERR_IRQ) ++dma_errors;
}

static void on_extractor(unsigned id) {
  (void)id;
  const uint32_t status = hoofr_extract_irq_status();
  hoofr_extract_clear_irq(status);
  if (status & HOOFR_EXTRACT_IRQ_OVERFLOW) ++overflows;
}

static void on_matcher(unsigned id) {
  (void)id;
  const uint32_t status = hoofr_match_irq_status();
  hoofr_match_clear_irq(status);
  if (status & (HOOFR_MATCH_IRQ_DONE | HOOFR_MATCH_IRQ_ERROR)) ++matches_done;
}

/* Ends the run: "APP: <why>" on the console, exit code 1. */
__attribute__((noreturn, format(printf, 2, 3))) static void fail(const struct hoofr_pipeline* p,
                                                                 const char* format, ...) {
  va_list args;
  va_start(args, format);
  printf("%s: ", p->app);
  vprintf(format, args);
  printf("\n");
  va_end(args);
  exit(1);
}

void hoofr_pipeline_init(struct hoofr_pipeline* p, const char* app, unsigned frame_buffers,
                         int drop_late_frames) {
  memset(p, 0, sizeof *p);
  p->app = app;
  const uint32_t mapping = MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_MAPPING);
  p->extract_sw = (mapping & SIMCTRL_MAPPING_HOOFR_EXTRACT_SW) != 0;
  p->match_sw = (mapping & SIMCTRL_MAPPING_HOOFR_MATCH_SW) != 0;
  p->drop_late_frames = drop_late_frames;
  if (!hoofr_extract_present())
    fail(p, "no HOOFR extractor at 0x%08x", (unsigned)SLAMVP_HOOFR_EXTRACT_BASE);
  if (!p->match_sw && !hoofr_match_present())
    fail(p, "no HOOFR matcher at 0x%08x", (unsigned)SLAMVP_HOOFR_MATCH_BASE);
  if (frame_buffers < 3 || frame_buffers > HOOFR_PIPELINE_MAX_BUFFERS)
    fail(p, "%u frame buffers: the VDMA takes 3 to %u", frame_buffers, HOOFR_PIPELINE_MAX_BUFFERS);
  p->frame_buffers = frame_buffers;
  hoofr_extract_read_config(&p->config);
  p->max_distance = simctrl_param(SIMCTRL_PARAM_HOOFR_MAX_DISTANCE);
  p->ratio_percent = simctrl_param(SIMCTRL_PARAM_HOOFR_RATIO_PERCENT);
  p->cells = p->config.cells_x * p->config.cells_y;
  p->capacity = p->config.max_keypoints + 1;
  p->camera = platform_camera(app);
  p->line_bytes = p->camera.width * p->camera.bytes_per_pixel;

  gic_init();
  gic_register(SLAMVP_IRQ_VDMA, on_vdma, 0x80);
  gic_enable(SLAMVP_IRQ_VDMA);
  if (!p->extract_sw) {
    gic_register(SLAMVP_IRQ_AXI_DMA_2, on_dma, 0x80);
    gic_register(SLAMVP_IRQ_HOOFR_EXTRACT, on_extractor, 0x80);
    gic_enable(SLAMVP_IRQ_AXI_DMA_2);
    gic_enable(SLAMVP_IRQ_HOOFR_EXTRACT);
  }
  if (!p->match_sw) {
    gic_register(SLAMVP_IRQ_HOOFR_MATCH, on_matcher, 0x80);
    gic_enable(SLAMVP_IRQ_HOOFR_MATCH);
  }

  for (unsigned i = 0; i < frame_buffers; ++i)
    p->buffers[i] = platform_alloc(p->line_bytes * p->camera.height, 4096, "a frame buffer");
  /* The IP's lists in turn; the CPU's: the current and the previous. */
  const uint32_t list_bytes = p->capacity * HOOFR_RECORD_BYTES;
  for (unsigned i = 0; i < (p->extract_sw ? 2u : HOOFR_PIPELINE_LISTS); ++i)
    p->lists[i] = platform_alloc(list_bytes, 64, "a keypoint list");
  if (p->extract_sw)
    p->scratch = (void*)(uintptr_t)platform_alloc(
        hoofr_extract_sw_scratch_bytes(p->camera.width, p->camera.height, &p->config), 64,
        "the CPU's extraction scratch");
  p->results = (struct hoofr_match_result*)(uintptr_t)platform_alloc(
      p->capacity * HOOFR_MATCH_RESULT_BYTES, 64, "the match results");
  p->matches = (struct simctrl_match*)(uintptr_t)platform_alloc(
      p->capacity * (uint32_t)sizeof(struct simctrl_match), 64, "the match report");
}

void hoofr_pipeline_start(struct hoofr_pipeline* p) {
  const struct vdma_s2mm_config capture = {
      p->buffers, p->frame_buffers, p->line_bytes, p->camera.height, p->line_bytes, 1, 1, 1};
  capture_start_frames(&capture);
  if (!p->extract_sw) {
    dma_reset();
    dma_run(DMA_CHANNEL_S2MM, DMA_CR_IOC_IRQ_EN | DMA_CR_ERR_IRQ_EN, 0);
    hoofr_extract_arm(p->lists[0], p->capacity);
    hoofr_extract_start(&p->config, HOOFR_EXTRACT_CONTROL_IRQ_OVERFLOW);
  }
}

struct hoofr_frame hoofr_pipeline_extract(struct hoofr_pipeline* p) {
  struct hoofr_frame f = {0, 0, 0, 0};
  simctrl_stage_begin(SIMCTRL_STAGE_EXTRACT);
  if (!p->extract_sw) {
    trace_begin(1, "wait for the IP's list");
    wait_for_interrupt_count(&lists_done, (int)p->processed + 1, WAKEUPS);
    trace_end(1);
    f.list = p->lists[p->processed % HOOFR_PIPELINE_LISTS];
    const struct hoofr_record* end = hoofr_extract_list_end(f.list);
    hoofr_extract_arm(p->lists[(p->processed + 1) % HOOFR_PIPELINE_LISTS], p->capacity);
    if (dma_errors || !end)
      fail(p, "list %u: no end record (DMA status 0x%08x)", p->processed,
           (unsigned)dma_status(DMA_CHANNEL_S2MM));
    f.frame = end->u.end.frame;
    f.count = end->u.end.keypoints;
    f.dropped = end->u.end.dropped + end->u.end.lost;
    if (f.frame != p->processed)
      fail(p, "list %u is of camera frame %u: a frame was missed", p->processed, f.frame);
  } else {
    trace_begin(1, "wait for the frame");
    wait_for_interrupt_count(&vdma_frames, (int)p->frame + 1, WAKEUPS);
    trace_end(1);
    if (p->drop_late_frames && vdma_frames - 1 > (int)p->frame)
      p->frame = (unsigned)vdma_frames - 1; /* the newest */
    f.frame = p->frame;
    f.list = p->lists[p->processed % 2];
    trace_begin(2, "extract (CPU)");
    const struct hoofr_extract_result r =
        hoofr_extract_sw((const uint8_t*)(uintptr_t)p->buffers[f.frame % p->frame_buffers],
                         p->camera.width, p->camera.height, p->line_bytes, &p->config, p->scratch,
                         (struct hoofr_record*)(uintptr_t)f.list);
    trace_end(2);
    /* Frame f + N goes into frame f's buffer once frame f + N - 1 is done. */
    if (vdma_frames > (int)(f.frame + p->frame_buffers - 1))
      fail(p, "frame %u was overwritten before its extraction ended (%u frame buffers)", f.frame,
           p->frame_buffers);
    f.count = r.keypoints;
    f.dropped = r.dropped;
  }
  simctrl_stage_end(SIMCTRL_STAGE_EXTRACT, f.frame);
  for (; p->next_unreported < f.frame; ++p->next_unreported, ++p->skipped)
    simctrl_frame_done(p->next_unreported, 0, 0);
  p->next_unreported = f.frame + 1;
  simctrl_report(SIMCTRL_REPORT_KEYPOINTS, f.frame, f.list, f.count);
  return f;
}

unsigned hoofr_pipeline_match(struct hoofr_pipeline* p, const struct hoofr_match_table* queries,
                              const struct hoofr_match_table* candidates, unsigned frame,
                              uint16_t* best) {
  simctrl_stage_begin(SIMCTRL_STAGE_MATCH);
  if (!p->match_sw) {
    trace_begin(3, "wait for the matcher");
    const int target = matches_done + 1;
    hoofr_match_start(p->config.cells_x, p->config.cells_y, queries, candidates,
                      (uint32_t)(uintptr_t)p->results, 1);
    wait_for_interrupt_count(&matches_done, target, WAKEUPS);
    trace_end(3);
    if (hoofr_match_status() & HOOFR_MATCH_STATUS_ERROR)
      fail(p, "frame %u: the matcher stopped with error %u at 0x%08x", frame,
           (unsigned)hoofr_match_error(), (unsigned)hoofr_match_error_address());
  } else {
    trace_begin(3, "match (CPU)");
    hoofr_match_sw((const struct hoofr_record*)(uintptr_t)queries->records,
                   (const uint16_t*)(uintptr_t)queries->index,
                   (const struct hoofr_record*)(uintptr_t)candidates->records,
                   (const uint16_t*)(uintptr_t)candidates->index, p->config.cells_x,
                   p->config.cells_y, p->results);
    trace_end(3);
  }
  /* The software's part: the threshold and the ratio test. A query with
   * one candidate has no second best and passes the ratio test. */
  unsigned accepted = 0;
  for (unsigned q = 0; q < queries->count; ++q) {
    const struct hoofr_match_result* r = &p->results[q];
    const int ok = r->best_index != HOOFR_MATCH_NONE && r->best_distance <= p->max_distance &&
                   (r->second_distance == HOOFR_MATCH_NONE ||
                    100u * r->best_distance < p->ratio_percent * r->second_distance);
    struct simctrl_match* m = &p->matches[q];
    m->query = (uint16_t)q;
    m->best = r->best_index;
    m->best_distance = r->best_distance;
    m->second_distance = r->second_distance;
    m->candidates = r->candidates;
    m->accepted = (uint8_t)ok;
    m->reserved = 0;
    if (best) best[q] = ok ? r->best_index : HOOFR_MATCH_NONE;
    accepted += (unsigned)ok;
  }
  simctrl_stage_end(SIMCTRL_STAGE_MATCH, frame);
  simctrl_report(SIMCTRL_REPORT_MATCHES, frame, (uint32_t)(uintptr_t)p->matches, queries->count);
  return accepted;
}

void hoofr_pipeline_frame_done(struct hoofr_pipeline* p, unsigned frame, unsigned matches) {
  simctrl_frame_done(frame, 1, matches);
  ++p->processed;
  if (p->extract_sw) p->frame = frame + 1;
}
