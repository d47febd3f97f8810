/* A feature tracker: FAST + BRIEF corners from the IP seed tracks; each
 * frame every track's window is predicted (constant image velocity; the
 * window grows with each miss), searched for the track's descriptor by the
 * correlator IP or by the CPU (software.mapping.correlate), and a match
 * under the distance threshold moves the track; a track missed more than
 * max_misses times in a row is dropped; new tracks start at the strongest
 * corners away from the others. Settings: software.track (sim control's
 * PARAM registers). Each processed frame's tracks and its end go to the
 * platform (tracks.csv, frames.csv t_pose_ns, processed, matches).
 *
 * Frames: the VDMA writes every frame into a ring of FRAME_BUFFERS; the IP's
 * feature lists land in a ring of LISTS buffers, the DMA re-armed in its
 * interrupt. With drop_late_frames the tracker, when behind, takes the
 * newest frame (hw: the next the correlator can still be armed for) and
 * reports the skipped ones as not processed; without it, it takes every
 * frame in order and fails the run if the VDMA ring or the correlator's
 * arming cannot keep up. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "capture.h"
#include "correlator.h"
#include "correlator_sw.h"
#include "dma.h"
#include "fast_brief.h"
#include "gic.h"
#include "mmio.h"
#include "needs.h"
#include "platform.h"
#include "simctrl/regs.h"
#include "trace.h"
#include "vdma.h"
#include "vdma/regs.h"

SLAMVP_NEEDS("vdma");
SLAMVP_NEEDS("fast_brief");
SLAMVP_NEEDS("dma");
SLAMVP_NEEDS_WHEN("correlator", "correlate", "hw");

#define FRAME_BUFFERS 8u
#define MAX_OVERRUNS_IN_A_ROW 8u /* searches dropped in a row before the run is given up */
#define LISTS 4u
#define MAX_TRACKS 64
#define MAX_WINDOW 48
#define WAKEUPS 100000000u

struct track {
  uint32_t id;
  float x, y, vx, vy; /* position (px) and velocity (px per frame) */
  uint8_t descriptor[16];
  unsigned misses;
};

static struct track tracks[MAX_TRACKS];
static unsigned track_count;
static uint32_t next_id;
static struct correlator_slot slots[MAX_TRACKS];
static struct correlator_result results[MAX_TRACKS];
static struct simctrl_track report_rows[2 * MAX_TRACKS];
static struct simctrl_correlation correlation_rows[MAX_TRACKS];

static unsigned capacity; /* list records, end record included */
static int width, height; /* the camera's (sim control's PLATFORM registers) */
static uint32_t lists[LISTS];
static volatile int vdma_frames, lists_done, correlations_done, errors;
static volatile uint32_t list_frame[LISTS];

CAPTURE_VDMA_HANDLER(on_vdma, vdma_frames)

static void on_dma(unsigned id) {
  (void)id;
  const uint32_t status = capture_list_interrupt();
  if (status & DMA_SR_ERR_IRQ) ++errors;
  if (!(status & DMA_SR_IOC_IRQ)) return;
  const unsigned b = (unsigned)lists_done % LISTS;
  const struct fast_brief_record* end = fast_brief_list_end(lists[b]);
  list_frame[b] = end ? end->u.end.frame : 0xFFFFFFFFu;
  ++lists_done;
  fast_brief_arm(lists[(unsigned)lists_done % LISTS], capacity);
}

static void on_correlator(unsigned id) {
  (void)id;
  correlator_clear_irq(correlator_irq_status());
  ++correlations_done;
}

static uint32_t param(unsigned n) {
  return MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_PARAM(n));
}

/* The IP's list of `frame` in the ring, or 0. */
static const struct fast_brief_record* list_of(unsigned frame, unsigned* count) {
  for (unsigned b = 0; b < LISTS; ++b) {
    if (list_frame[b] != frame) continue;
    const struct fast_brief_record* list = (const struct fast_brief_record*)(uintptr_t)lists[b];
    unsigned n = 0;
    while (list[n].kind == FAST_BRIEF_KIND_FEATURE) ++n;
    *count = n;
    return list;
  }
  return 0;
}

static void frame_done(unsigned frame, int processed, unsigned matches) {
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_FRAME) = frame;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_FRAME_MATCHES) = matches;
  MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_FRAME_DONE) = processed ? 1u : 0u;
}

static int round_px(float v) {
  return (int)(v < 0 ? v - 0.5f : v + 0.5f);
}

#define MARGIN 4 /* a track predicted this close to the border, or outside, has left */

/* Drops the tracks whose prediction `gap` frames on leaves the image: near
 * the border the window is cut and the best of what is left is no match. */
static void drop_leaving(unsigned gap) {
  unsigned kept = 0;
  for (unsigned i = 0; i < track_count; ++i) {
    const float px = tracks[i].x + tracks[i].vx * (float)gap,
                py = tracks[i].y + tracks[i].vy * (float)gap;
    if (px < MARGIN || py < MARGIN || px > width - 1 - MARGIN || py > height - 1 - MARGIN) continue;
    tracks[kept++] = tracks[i];
  }
  track_count = kept;
}

/* The windows of the tracks `gap` frames on. */
static void predict(unsigned gap, unsigned window) {
  for (unsigned i = 0; i < track_count; ++i) {
    const struct track* t = &tracks[i];
    unsigned half = window * (1 + t->misses);
    if (half > MAX_WINDOW) half = MAX_WINDOW;
    const int px = round_px(t->x + t->vx * (float)gap), py = round_px(t->y + t->vy * (float)gap);
    slots[i].x0 = px - (int)half;
    slots[i].y0 = py - (int)half;
    slots[i].x1 = px + (int)half;
    slots[i].y1 = py + (int)half;
    slots[i].enabled = 1;
    memcpy(slots[i].descriptor, t->descriptor, 16);
  }
  for (unsigned i = track_count; i < MAX_TRACKS; ++i) slots[i].enabled = 0;
}

int main(void) {
  const int correlate_sw =
      (MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_MAPPING) & SIMCTRL_MAPPING_CORRELATE_SW) != 0;
  unsigned max_tracks = param(SIMCTRL_PARAM_MAX_TRACKS);
  const int drop_late = param(SIMCTRL_PARAM_DROP_LATE_FRAMES) != 0;
  const unsigned window = param(SIMCTRL_PARAM_WINDOW);
  const unsigned max_distance = param(SIMCTRL_PARAM_MAX_DISTANCE);
  const unsigned max_misses = param(SIMCTRL_PARAM_MAX_MISSES);
  const int separation = (int)param(SIMCTRL_PARAM_MIN_SEPARATION);
  if (!fast_brief_present() || (!correlate_sw && !correlator_present())) {
    printf("track: the FAST + BRIEF IP%s is missing\n", correlate_sw ? "" : " or the correlator");
    return 1;
  }
  if (!correlate_sw && max_tracks > correlator_cores()) max_tracks = correlator_cores();
  if (max_tracks > MAX_TRACKS) max_tracks = MAX_TRACKS;
  struct fast_brief_config config;
  fast_brief_read_config(&config);
  capacity = config.max_features + 1;
  printf("track: correlation on the %s, %u tracks, window %u, distance %u, %s\n",
         correlate_sw ? "CPU" : "IP", max_tracks, window, max_distance,
         drop_late ? "late frames dropped" : "every frame");

  gic_init();
  gic_register(SLAMVP_IRQ_VDMA, on_vdma, 0x80);
  gic_register(SLAMVP_IRQ_AXI_DMA_2, on_dma, 0x40); /* re-arm before the next list comes */
  gic_register(SLAMVP_IRQ_CORRELATOR, on_correlator, 0x80);
  gic_enable(SLAMVP_IRQ_VDMA);
  gic_enable(SLAMVP_IRQ_AXI_DMA_2);
  gic_enable(SLAMVP_IRQ_CORRELATOR);
  irq_enable();

  const struct platform_camera camera = platform_camera("track");
  width = (int)camera.width;
  height = (int)camera.height;
  const uint32_t line_bytes = camera.width * camera.bytes_per_pixel;
  static uint32_t buffers[FRAME_BUFFERS];
  for (unsigned i = 0; i < FRAME_BUFFERS; ++i)
    buffers[i] = platform_alloc(line_bytes * camera.height, 4096, "a frame buffer");
  for (unsigned b = 0; b < LISTS; ++b)
    lists[b] = platform_alloc(capacity * FAST_BRIEF_RECORD_BYTES, 64, "a feature list");
  const struct vdma_s2mm_config capture = {
      buffers, FRAME_BUFFERS, line_bytes, camera.height, line_bytes, 1, 1, 1};
  for (unsigned b = 0; b < LISTS; ++b) list_frame[b] = 0xFFFFFFFFu;
  capture_start_frames(&capture);
  CAPTURE_START_LISTS(lists[0], capacity, &config, 0);
  int armed = 0; /* correlator armings: each ends with a DONE interrupt */
  if (!correlate_sw) {
    correlator_arm(CORR_CONTROL_IRQ_DONE); /* no slots yet: frame 0 only starts the loop */
    ++armed;
  }

  unsigned frame = 0, previous = 0, skipped = 0;
  unsigned next_unreported = 0; /* frames below it are reported (processed or skipped) */
  unsigned overruns_in_a_row = 0;
  int first = 1;
  for (;;) {
    /* Wait for the frame: its correlation (hw) or its pixels in DDR (sw), and its corners. */
    trace_begin(1, "wait");
    if (!correlate_sw) {
      wait_for_interrupt_count(&correlations_done, armed, WAKEUPS);
      frame = correlator_frame();
    } else {
      wait_for_interrupt_count(&vdma_frames, (int)frame + 1, WAKEUPS);
      if (drop_late && vdma_frames - 1 > (int)frame) frame = (unsigned)vdma_frames - 1;
    }
    unsigned corners = 0;
    const struct fast_brief_record* list = 0;
    /* A list per frame, in turn: once LISTS later lists are in, this one is gone. */
    while (!(list = list_of(frame, &corners)) && !errors && lists_done <= (int)(frame + LISTS))
      wait_for_interrupt_count(&lists_done, lists_done + 1, WAKEUPS);
    trace_end(1);
    if (!list) {
      printf("track: no feature list for frame %u (overwritten, or a DMA error)\n", frame);
      return 1;
    }
    const unsigned gap = first ? 1 : frame - previous;
    if (!first && gap != 1 && !drop_late) {
      printf("track: frame %u came after %u: a frame was missed\n", frame, previous);
      return 1;
    }
    unsigned skipped_now = 0;
    for (unsigned f = next_unreported; f < frame; ++f, ++skipped_now) frame_done(f, 0, 0);
    skipped += skipped_now;

    /* Correlate the predicted windows (hw: those armed for this frame). */
    if (correlate_sw) drop_leaving(gap);
    predict(gap, window);
    if (!correlate_sw) {
      for (unsigned i = 0; i < track_count; ++i) correlator_result(i, &results[i]);
    } else {
      trace_begin(2, "correlate (CPU)");
      correlator_sw_search((const uint8_t*)(uintptr_t)buffers[frame % FRAME_BUFFERS], camera.width,
                           camera.height, line_bytes, slots, track_count, results);
      trace_end(2);
      if (vdma_frames > (int)(frame + FRAME_BUFFERS - 1)) {
        if (!drop_late) {
          printf("track: frame %u was overwritten before its search ended (a deeper VDMA ring?)\n",
                 frame);
          return 1;
        }
        /* Behind the camera with frames to drop: this search read pixels of a
         * later frame, so its results are not this frame's. Drop it as a late
         * frame and go on from the newest. The tracks stay where they were
         * but count a miss each, and one missed more than max_misses times in
         * a row goes: windows grown too large for the CPU end in fresh
         * tracks, with small windows, instead of in overrun after overrun. */
        printf("track: frame %u overwritten during its search: dropped\n", frame);
        frame_done(frame, 0, 0);
        ++skipped;
        next_unreported = frame + 1;
        const unsigned searched_late = track_count;
        unsigned kept = 0;
        for (unsigned i = 0; i < track_count; ++i)
          if (++tracks[i].misses <= max_misses) tracks[kept++] = tracks[i];
        track_count = kept;
        /* Every search overrun, over and over: no frame would ever be done. */
        if (++overruns_in_a_row == MAX_OVERRUNS_IN_A_ROW) {
          printf(
              "track: %u searches in a row (%u tracks, window %u) outlasted the VDMA ring of %u "
              "frames: the CPU cannot keep up with this camera (lower camera.fps or "
              "software.track.window)\n",
              MAX_OVERRUNS_IN_A_ROW, searched_late, window, FRAME_BUFFERS);
          return 1;
        }
        continue;
      }
      /* A search done in time (a frame with no tracks searched nothing). */
      if (track_count > 0) overruns_in_a_row = 0;
    }

    const unsigned searched = track_count;
    for (unsigned i = 0; i < searched; ++i)
      correlation_rows[i] = (struct simctrl_correlation){
          (uint16_t)i, (uint16_t)results[i].distance, (int16_t)results[i].x, (int16_t)results[i].y,
          (uint32_t)results[i].valid};

    /* Update: matches move their tracks, misses coast, lost tracks go. */
    trace_begin(3, "update");
    unsigned rows = 0, matches = 0, kept = 0;
    for (unsigned i = 0; i < track_count; ++i) {
      struct track t = tracks[i];
      const float px = t.x + t.vx * (float)gap, py = t.y + t.vy * (float)gap;
      if (results[i].valid && results[i].distance <= max_distance) {
        t.vx = ((float)results[i].x - t.x) / (float)gap;
        t.vy = ((float)results[i].y - t.y) / (float)gap;
        t.x = (float)results[i].x;
        t.y = (float)results[i].y;
        t.misses = 0;
        ++matches;
        report_rows[rows++] = (struct simctrl_track){
            t.id, (int16_t)results[i].x, (int16_t)results[i].y, (uint16_t)results[i].distance, 0};
      } else {
        t.x = px;
        t.y = py;
        if (++t.misses > max_misses) continue;
      }
      tracks[kept++] = t;
    }
    track_count = kept;
    trace_end(3);

    /* Refill from the strongest corners away from every track. */
    trace_begin(4, "refill");
    static uint8_t taken[2048];
    memset(taken, 0, sizeof taken);
    while (track_count < max_tracks) {
      int best = -1;
      for (unsigned c = 0; c < corners && c < sizeof taken; ++c) {
        if (taken[c] || (best >= 0 && list[c].score <= list[best].score)) continue;
        int near = 0;
        for (unsigned i = 0; i < track_count && !near; ++i) {
          const float dx = tracks[i].x - (float)list[c].x, dy = tracks[i].y - (float)list[c].y;
          near = dx * dx + dy * dy < (float)(separation * separation);
        }
        if (near) {
          taken[c] = 1;
          continue;
        }
        best = (int)c;
      }
      if (best < 0) break;
      taken[best] = 1;
      struct track* t = &tracks[track_count++];
      t->id = next_id++;
      t->x = (float)list[best].x;
      t->y = (float)list[best].y;
      t->vx = t->vy = 0;
      t->misses = 0;
      memcpy(t->descriptor, list[best].u.descriptor, 16);
      report_rows[rows++] =
          (struct simctrl_track){t->id, (int16_t)list[best].x, (int16_t)list[best].y, 0, 0};
    }
    trace_end(4);

    /* Arm the correlator for the next frame the tracks can still reach. */
    unsigned next = frame + 1;
    if (!correlate_sw) {
      if (fast_brief_status() & FAST_BRIEF_STATUS_BUSY) { /* frame + 1 has begun */
        if (!drop_late) {
          printf("track: too late to arm the correlator for frame %u\n", frame + 1);
          return 1;
        }
        next = frame + 2;
      }
      drop_leaving(next - frame);
      predict(next - frame, window);
      for (unsigned i = 0; i < MAX_TRACKS && i < correlator_cores(); ++i)
        correlator_load(i, &slots[i]);
      correlator_arm(CORR_CONTROL_IRQ_DONE);
      ++armed;
    }

    trace_begin(5, "report");
    MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_FRAME) = frame;
    MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_ADDRESS) = (uint32_t)(uintptr_t)correlation_rows;
    MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_COUNT) = searched;
    MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_COMMIT) = SIMCTRL_REPORT_CORRELATIONS;
    MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_ADDRESS) = (uint32_t)(uintptr_t)report_rows;
    MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_COUNT) = rows;
    MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_REPORT_COMMIT) = SIMCTRL_REPORT_TRACKS;
    frame_done(frame, 1, matches);
    trace_end(5);
    printf("frame %u: %u tracks, %u matched, %u frames skipped so far\n", frame, track_count,
           matches, skipped);
    previous = frame;
    next_unreported = frame + 1;
    first = 0;
    if (correlate_sw) frame = frame + 1;
  }
}
