/* The HOOFR front end (seed 000) per frame: keypoints (the HOOFR extractor
 * IP or the CPU), matching against the previous frame (the HOOFR matcher IP
 * or the CPU), the threshold and ratio test in software, and the matches
 * reported, as software.mapping.{hoofr_extract,hoofr_match} say.
 *
 * Both paths take the same settings: the extractor's registers (threshold,
 * top-K, max keypoints, its grid; reset to the scenario's ips.hoofr_extract)
 * and sim control's software.hoofr (max_distance, ratio). The VDMA writes
 * every frame into a ring of eight buffers in both (at 720p the CPU takes
 * up to three frame periods to extract one). hw extraction: the IP's list
 * of each frame comes through the AXI DMA's S2MM channel (simple mode,
 * three list buffers in turn: the previous frame's, the current and the
 * next, re-armed at each IOC); every frame is processed, and a missed list
 * ends the run. sw extraction: the CPU extracts the newest frame the VDMA
 * has written, so when it is slower than the camera the frames in between
 * are reported as skipped (and matching is against the last frame
 * processed). The frame size and the grid are the platform's; every buffer
 * is sized from them and from max_keypoints. A frame overwritten before
 * the CPU is done with it, a malformed list or a matcher error ends the run
 * with exit code 1 and the reason. Runs until the platform stops it. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "capture.h"
#include "dma.h"
#include "gic.h"
#include "hoofr_extract.h"
#include "hoofr_extract_sw.h"
#include "hoofr_match.h"
#include "hoofr_match_sw.h"
#include "mmio.h"
#include "needs.h"
#include "platform.h"
#include "simctrl/regs.h"
#include "trace.h"
#include "vdma.h"
#include "vdma/regs.h"

SLAMVP_NEEDS("vdma");
SLAMVP_NEEDS("hoofr_extract"); /* its registers hold the settings of both paths */
SLAMVP_NEEDS_WHEN("dma", "hoofr_extract", "hw");
SLAMVP_NEEDS_WHEN("hoofr_match", "hoofr_match", "hw");

#define FRAME_BUFFERS 8u
#define LISTS 3u /* the IP's lists: previous, current, next */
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

static void simctrl(uint32_t offset, uint32_t value) {
  MMIO32(SLAMVP_SIMCTRL_BASE, offset) = value;
}

static void report(uint32_t kind, unsigned frame, uint32_t address, unsigned count) {
  simctrl(SIMCTRL_REPORT_FRAME, frame);
  simctrl(SIMCTRL_REPORT_ADDRESS, address);
  simctrl(SIMCTRL_REPORT_COUNT, count);
  simctrl(SIMCTRL_REPORT_COMMIT, kind);
}

static void stage_end(uint32_t stage, unsigned frame) {
  simctrl(SIMCTRL_STAGE_FRAME, frame);
  simctrl(SIMCTRL_STAGE_END, stage);
}

static void frame_done(unsigned frame, int processed, unsigned matches) {
  simctrl(SIMCTRL_FRAME, frame);
  simctrl(SIMCTRL_FRAME_MATCHES, matches);
  simctrl(SIMCTRL_FRAME_DONE, processed ? 1u : 0u);
}

int main(void) {
  const uint32_t mapping = MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_MAPPING);
  const int extract_sw = (mapping & SIMCTRL_MAPPING_HOOFR_EXTRACT_SW) != 0;
  const int match_sw = (mapping & SIMCTRL_MAPPING_HOOFR_MATCH_SW) != 0;
  if (!hoofr_extract_present()) {
    printf("hoofr: no HOOFR extractor at 0x%08x\n", (unsigned)SLAMVP_HOOFR_EXTRACT_BASE);
    return 1;
  }
  if (!match_sw && !hoofr_match_present()) {
    printf("hoofr: no HOOFR matcher at 0x%08x\n", (unsigned)SLAMVP_HOOFR_MATCH_BASE);
    return 1;
  }
  struct hoofr_extract_config config;
  hoofr_extract_read_config(&config);
  const unsigned max_distance =
      MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_PARAM(SIMCTRL_PARAM_HOOFR_MAX_DISTANCE));
  const unsigned ratio =
      MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_PARAM(SIMCTRL_PARAM_HOOFR_RATIO_PERCENT));
  const unsigned cells = config.cells_x * config.cells_y;
  const unsigned capacity = config.max_keypoints + 1; /* records, with the end record */
  printf(
      "hoofr: extraction on the %s, matching on the %s; %ux%u cells, threshold %u, top-%u, "
      "max %u keypoints; matches at distance <= %u and < %u%% of the second best\n",
      extract_sw ? "CPU" : "IP", match_sw ? "CPU" : "IP", config.cells_x, config.cells_y,
      config.threshold, config.top_k, config.max_keypoints, max_distance, ratio);

  gic_init();
  gic_register(SLAMVP_IRQ_VDMA, on_vdma, 0x80);
  gic_enable(SLAMVP_IRQ_VDMA);
  if (!extract_sw) {
    gic_register(SLAMVP_IRQ_AXI_DMA_2, on_dma, 0x80);
    gic_register(SLAMVP_IRQ_HOOFR_EXTRACT, on_extractor, 0x80);
    gic_enable(SLAMVP_IRQ_AXI_DMA_2);
    gic_enable(SLAMVP_IRQ_HOOFR_EXTRACT);
  }
  if (!match_sw) {
    gic_register(SLAMVP_IRQ_HOOFR_MATCH, on_matcher, 0x80);
    gic_enable(SLAMVP_IRQ_HOOFR_MATCH);
  }
  irq_enable();

  const struct platform_camera camera = platform_camera("hoofr");
  const uint32_t line_bytes = camera.width * camera.bytes_per_pixel;
  static uint32_t buffers[FRAME_BUFFERS];
  for (unsigned i = 0; i < FRAME_BUFFERS; ++i)
    buffers[i] = platform_alloc(line_bytes * camera.height, 4096, "a frame buffer");
  const uint32_t list_bytes = capacity * HOOFR_RECORD_BYTES;
  uint32_t lists[LISTS];
  for (unsigned i = 0; i < (extract_sw ? 2u : LISTS); ++i)
    lists[i] = platform_alloc(list_bytes, 64, "a keypoint list");
  void* scratch = 0;
  if (extract_sw)
    scratch = (void*)(uintptr_t)platform_alloc(
        hoofr_extract_sw_scratch_bytes(camera.width, camera.height, &config), 64,
        "the CPU's extraction scratch");
  uint32_t indexes[2];
  for (unsigned i = 0; i < 2; ++i)
    indexes[i] = platform_alloc((cells + 1) * 2u, 64, "a cell index");
  struct hoofr_match_result* results = (struct hoofr_match_result*)(uintptr_t)platform_alloc(
      capacity * HOOFR_MATCH_RESULT_BYTES, 64, "the match results");
  struct simctrl_match* matches = (struct simctrl_match*)(uintptr_t)platform_alloc(
      capacity * (uint32_t)sizeof(struct simctrl_match), 64, "the match report");

  const struct vdma_s2mm_config capture = {
      buffers, FRAME_BUFFERS, line_bytes, camera.height, line_bytes, 1, 1, 1};
  capture_start_frames(&capture);
  if (!extract_sw) {
    dma_reset();
    dma_run(DMA_CHANNEL_S2MM, DMA_CR_IOC_IRQ_EN | DMA_CR_ERR_IRQ_EN, 0);
    hoofr_extract_arm(lists[0], capacity);
    hoofr_extract_start(&config, HOOFR_EXTRACT_CONTROL_IRQ_OVERFLOW);
  }

  unsigned frame = 0, processed = 0, next_unreported = 0, skipped = 0;
  struct hoofr_match_table previous = {0, 0, 0};
  for (;; ++processed) {
    uint32_t list = 0;
    unsigned count = 0, dropped = 0;
    const unsigned slot = processed % 2;
    simctrl(SIMCTRL_STAGE_BEGIN, SIMCTRL_STAGE_EXTRACT);
    if (!extract_sw) {
      trace_begin(1, "wait for the IP's list");
      wait_for_interrupt_count(&lists_done, (int)processed + 1, WAKEUPS);
      trace_end(1);
      list = lists[processed % LISTS];
      const struct hoofr_record* end = hoofr_extract_list_end(list);
      hoofr_extract_arm(lists[(processed + 1) % LISTS], capacity);
      if (dma_errors || !end) {
        printf("hoofr: list %u: no end record (DMA status 0x%08x)\n", processed,
               (unsigned)dma_status(DMA_CHANNEL_S2MM));
        return 1;
      }
      frame = end->u.end.frame;
      count = end->u.end.keypoints;
      dropped = end->u.end.dropped + end->u.end.lost;
      if (frame != processed) {
        printf("hoofr: list %u is of camera frame %u: a frame was missed\n", processed, frame);
        return 1;
      }
    } else {
      trace_begin(1, "wait for the frame");
      wait_for_interrupt_count(&vdma_frames, (int)frame + 1, WAKEUPS);
      trace_end(1);
      if (vdma_frames - 1 > (int)frame) frame = (unsigned)vdma_frames - 1; /* the newest */
      list = lists[slot];
      trace_begin(2, "extract (CPU)");
      const struct hoofr_extract_result r = hoofr_extract_sw(
          (const uint8_t*)(uintptr_t)buffers[frame % FRAME_BUFFERS], camera.width, camera.height,
          line_bytes, &config, scratch, (struct hoofr_record*)(uintptr_t)list);
      trace_end(2);
      /* Frame f + 8 goes into frame f's buffer once frame f + 7 is done. */
      if (vdma_frames > (int)(frame + FRAME_BUFFERS - 1)) {
        printf("hoofr: frame %u was overwritten before its extraction ended\n", frame);
        return 1;
      }
      count = r.keypoints;
      dropped = r.dropped;
    }
    stage_end(SIMCTRL_STAGE_EXTRACT, frame);
    for (; next_unreported < frame; ++next_unreported, ++skipped) frame_done(next_unreported, 0, 0);
    next_unreported = frame + 1;
    report(SIMCTRL_REPORT_KEYPOINTS, frame, list, count);

    const struct hoofr_record* records = (const struct hoofr_record*)(uintptr_t)list;
    uint16_t* index = (uint16_t*)(uintptr_t)indexes[slot];
    if (hoofr_cell_index(records, count, cells, index) != 0) {
      printf("hoofr: frame %u: the keypoints are not in cell order\n", frame);
      return 1;
    }
    const struct hoofr_match_table current = {list, indexes[slot], count};
    unsigned accepted = 0;
    if (processed > 0) {
      simctrl(SIMCTRL_STAGE_BEGIN, SIMCTRL_STAGE_MATCH);
      if (!match_sw) {
        trace_begin(3, "wait for the matcher");
        hoofr_match_start(config.cells_x, config.cells_y, &previous, &current,
                          (uint32_t)(uintptr_t)results, 1);
        wait_for_interrupt_count(&matches_done, (int)processed, WAKEUPS);
        trace_end(3);
        if (hoofr_match_status() & HOOFR_MATCH_STATUS_ERROR) {
          printf("hoofr: frame %u: the matcher stopped with error %u at 0x%08x\n", frame,
                 (unsigned)hoofr_match_error(), (unsigned)hoofr_match_error_address());
          return 1;
        }
      } else {
        trace_begin(3, "match (CPU)");
        hoofr_match_sw((const struct hoofr_record*)(uintptr_t)previous.records,
                       (const uint16_t*)(uintptr_t)previous.index, records, index, config.cells_x,
                       config.cells_y, results);
        trace_end(3);
      }
      /* The software's part: the threshold and the ratio test. A query with
       * one candidate has no second best and passes the ratio test. */
      for (unsigned q = 0; q < previous.count; ++q) {
        const struct hoofr_match_result* r = &results[q];
        const int ok = r->best_index != HOOFR_MATCH_NONE && r->best_distance <= max_distance &&
                       (r->second_distance == HOOFR_MATCH_NONE ||
                        100u * r->best_distance < ratio * r->second_distance);
        matches[q].query = (uint16_t)q;
        matches[q].best = r->best_index;
        matches[q].best_distance = r->best_distance;
        matches[q].second_distance = r->second_distance;
        matches[q].candidates = r->candidates;
        matches[q].accepted = (uint8_t)ok;
        matches[q].reserved = 0;
        accepted += (unsigned)ok;
      }
      stage_end(SIMCTRL_STAGE_MATCH, frame);
      report(SIMCTRL_REPORT_MATCHES, frame, (uint32_t)(uintptr_t)matches, previous.count);
    }
    frame_done(frame, 1, accepted);
    previous = current;
    printf("frame %u: %u keypoints, %u matches", frame, count, accepted);
    if (dropped) printf(" (%u keypoints dropped)", dropped);
    if (skipped) printf(", %u frames skipped so far", skipped);
    printf("\n");
    if (extract_sw) ++frame;
  }
}
