/* The RGB-D HOOFR front end (seed 000) per frame: keypoints (the HOOFR
 * extractor IP or the CPU), matching against the keyframe's keypoints (the
 * HOOFR matcher IP or the CPU), the threshold and ratio test, then the pose
 * on the CPU (sw/slam: the keyframe's points back-projected with its depth,
 * RANSAC over 3-D-3-D samples, Gauss-Newton on the reprojection error), as
 * software.mapping.{hoofr_extract,hoofr_match} say. Each frame's pose (camera
 * to world; the first frame's camera is the world) goes to the platform
 * (trajectory.tum, frames.csv), with its keypoints and matches.
 *
 * Extraction and matching are the hoofr app's (sw/apps/hoofr/main.c): the
 * same settings, the same buffers and checks. The depth stream comes through
 * the second VDMA (platform.depth_vdma) into a ring of eight buffers beside
 * the grey one; the pose stage waits for its frame's depth. The keyframe's
 * keypoint records and cell index are copied when a frame becomes the
 * keyframe (the IP's list buffers are reused). A frame without a pose (too
 * few matches with depth, too few inliers) keeps the last pose and is
 * reported lost (sw/slam/tracker.h). Sizes and the camera model are the
 * platform's; a malformed list, a matcher error or a frame overwritten before
 * the CPU is done with it ends the run with exit code 1 and the reason. */
#include <new>

extern "C" {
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
}

#include "sw/slam/tracker.h"

SLAMVP_NEEDS("vdma");
SLAMVP_NEEDS("depth_vdma");
SLAMVP_NEEDS("hoofr_extract"); /* its registers hold the settings of both paths */
SLAMVP_NEEDS_WHEN("dma", "hoofr_extract", "hw");
SLAMVP_NEEDS_WHEN("hoofr_match", "hoofr_match", "hw");

namespace {

constexpr unsigned kMaxFrameBuffers = 32; /* the VDMA's FRMSTORE */
constexpr unsigned kLists = 3;            /* the IP's lists: previous, current, next */
constexpr unsigned kWakeups = 100000000u;

volatile int vdma_frames, depth_frames, lists_done, dma_errors, overflows, matches_done;

CAPTURE_VDMA_HANDLER(on_vdma, vdma_frames)

void on_depth_vdma(unsigned) {
  const uint32_t status = depth_vdma_s2mm_status();
  depth_vdma_s2mm_clear(status & (VDMA_SR_FRMCNT_IRQ | VDMA_SR_ERR_IRQ));
  if (status & VDMA_SR_FRMCNT_IRQ) ++depth_frames;
}

void on_dma(unsigned) {
  const uint32_t status = capture_list_interrupt();
  if (status & DMA_SR_IOC_IRQ) ++lists_done;
  if (status & DMA_SR_ERR_IRQ) ++dma_errors;
}

void on_extractor(unsigned) {
  const uint32_t status = hoofr_extract_irq_status();
  hoofr_extract_clear_irq(status);
  if (status & HOOFR_EXTRACT_IRQ_OVERFLOW) ++overflows;
}

void on_matcher(unsigned) {
  const uint32_t status = hoofr_match_irq_status();
  hoofr_match_clear_irq(status);
  if (status & (HOOFR_MATCH_IRQ_DONE | HOOFR_MATCH_IRQ_ERROR)) ++matches_done;
}

void simctrl(uint32_t offset, uint32_t value) {
  MMIO32(SLAMVP_SIMCTRL_BASE, offset) = value;
}

uint32_t param(unsigned n) {
  return MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_PARAM(n));
}

double param_double(unsigned low) {
  const uint64_t bits = uint64_t{param(low)} | uint64_t{param(low + 1)} << 32;
  double value;
  memcpy(&value, &bits, sizeof value);
  return value;
}

void report(uint32_t kind, unsigned frame, uint32_t address, unsigned count) {
  simctrl(SIMCTRL_REPORT_FRAME, frame);
  simctrl(SIMCTRL_REPORT_ADDRESS, address);
  simctrl(SIMCTRL_REPORT_COUNT, count);
  simctrl(SIMCTRL_REPORT_COMMIT, kind);
}

void stage_end(uint32_t stage, unsigned frame) {
  simctrl(SIMCTRL_STAGE_FRAME, frame);
  simctrl(SIMCTRL_STAGE_END, stage);
}

void frame_done(unsigned frame, bool processed, unsigned matches) {
  simctrl(SIMCTRL_FRAME, frame);
  simctrl(SIMCTRL_FRAME_MATCHES, matches);
  simctrl(SIMCTRL_FRAME_DONE, processed ? 1u : 0u);
}

uint32_t address_of(const void* p) {
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(p));
}

template <class T>
T* at(uint32_t address) {
  return reinterpret_cast<T*>(static_cast<uintptr_t>(address));
}

// The tracker (about 400 KB of fixed storage), built in main once the
// platform has said what the camera is.
alignas(slam::Tracker) unsigned char tracker_storage[sizeof(slam::Tracker)];
slam::Pixel pixels[slam::Tracker::kCapacity];
uint16_t match_of_keyframe[slam::Tracker::kCapacity];
simctrl_pose pose_report;

long millimetres(double metres) {
  return static_cast<long>(metres * 1000.0 + (metres < 0 ? -0.5 : 0.5));
}

}  // namespace

int main() {
  const uint32_t mapping = MMIO32(SLAMVP_SIMCTRL_BASE, SIMCTRL_MAPPING);
  const bool extract_sw = (mapping & SIMCTRL_MAPPING_HOOFR_EXTRACT_SW) != 0;
  const bool match_sw = (mapping & SIMCTRL_MAPPING_HOOFR_MATCH_SW) != 0;
  if (!hoofr_extract_present()) {
    printf("frontend: no HOOFR extractor at 0x%08x\n", (unsigned)SLAMVP_HOOFR_EXTRACT_BASE);
    return 1;
  }
  if (!match_sw && !hoofr_match_present()) {
    printf("frontend: no HOOFR matcher at 0x%08x\n", (unsigned)SLAMVP_HOOFR_MATCH_BASE);
    return 1;
  }
  hoofr_extract_config config;
  hoofr_extract_read_config(&config);
  if (config.max_keypoints > slam::Tracker::kCapacity) {
    printf("frontend: max_keypoints %u is more than the tracker holds (%u)\n",
           (unsigned)config.max_keypoints, slam::Tracker::kCapacity);
    return 1;
  }
  const unsigned max_distance = param(SIMCTRL_PARAM_HOOFR_MAX_DISTANCE);
  const unsigned ratio = param(SIMCTRL_PARAM_HOOFR_RATIO_PERCENT);
  const struct platform_camera camera = platform_camera("frontend");
  const struct platform_depth depth_stream = platform_depth("frontend");

  slam::TrackerParams params;
  params.pose.hypotheses = param(SIMCTRL_PARAM_FRONTEND_HYPOTHESES);
  params.pose.min_inliers = param(SIMCTRL_PARAM_FRONTEND_MIN_INLIERS);
  params.pose.inlier_pixels = param_double(SIMCTRL_PARAM_FRONTEND_INLIER_PIXELS_LO);
  params.keyframe_translation = param_double(SIMCTRL_PARAM_FRONTEND_KEYFRAME_METRES_LO);
  params.keyframe_rotation_cos = param_double(SIMCTRL_PARAM_FRONTEND_KEYFRAME_COS_LO);
  params.keyframe_inlier_ratio = param_double(SIMCTRL_PARAM_FRONTEND_KEYFRAME_RATIO_LO);
  params.pose.min_inlier_ratio = param_double(SIMCTRL_PARAM_FRONTEND_INLIER_RATIO_LO);
  params.pose.confidence = param_double(SIMCTRL_PARAM_FRONTEND_CONFIDENCE_LO);
  // The matcher's reach, one extractor cell (the grid spans the frame less
  // the 31-pixel border each side), in the smaller of its two sizes.
  const double cell_width = double(camera.width - 62) / config.cells_x;
  const double cell_height = double(camera.height - 62) / config.cells_y;
  params.max_flow_pixels = param_double(SIMCTRL_PARAM_FRONTEND_FLOW_CELLS_LO) *
                           (cell_width < cell_height ? cell_width : cell_height);
  const bool drop_late_frames = param(SIMCTRL_PARAM_FRONTEND_DROP_LATE_FRAMES) != 0;
  const unsigned frame_buffers = param(SIMCTRL_PARAM_FRONTEND_FRAME_BUFFERS);
  if (frame_buffers < 3 || frame_buffers > kMaxFrameBuffers) {
    printf("frontend: %u frame buffers: the VDMA takes 3 to %u\n", frame_buffers, kMaxFrameBuffers);
    return 1;
  }
  const slam::Camera model{depth_stream.fx, depth_stream.fy, depth_stream.cx, depth_stream.cy};
  slam::Tracker& tracker = *new (tracker_storage) slam::Tracker(model, params);

  const unsigned cells = config.cells_x * config.cells_y;
  const unsigned capacity = config.max_keypoints + 1; /* records, with the end record */
  printf(
      "frontend: extraction on the %s, matching on the %s; %ux%u cells, max %u keypoints; "
      "%u RANSAC samples, %u inliers at least; depth %u per metre\n",
      extract_sw ? "CPU" : "IP", match_sw ? "CPU" : "IP", (unsigned)config.cells_x,
      (unsigned)config.cells_y, (unsigned)config.max_keypoints, params.pose.hypotheses,
      params.pose.min_inliers, depth_stream.units_per_metre);

  gic_init();
  gic_register(SLAMVP_IRQ_VDMA, on_vdma, 0x80);
  gic_enable(SLAMVP_IRQ_VDMA);
  gic_register(SLAMVP_IRQ_DEPTH_VDMA, on_depth_vdma, 0x80);
  gic_enable(SLAMVP_IRQ_DEPTH_VDMA);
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

  const uint32_t line_bytes = camera.width * camera.bytes_per_pixel;
  const uint32_t depth_line_bytes = camera.width * 2u;
  static uint32_t buffers[kMaxFrameBuffers], depth_buffers[kMaxFrameBuffers];
  for (unsigned i = 0; i < frame_buffers; ++i)
    buffers[i] = platform_alloc(line_bytes * camera.height, 4096, "a frame buffer");
  for (unsigned i = 0; i < frame_buffers; ++i)
    depth_buffers[i] = platform_alloc(depth_line_bytes * camera.height, 4096, "a depth buffer");
  const uint32_t list_bytes = capacity * HOOFR_RECORD_BYTES;
  uint32_t lists[kLists];
  for (unsigned i = 0; i < (extract_sw ? 1u : kLists); ++i)
    lists[i] = platform_alloc(list_bytes, 64, "a keypoint list");
  const uint32_t keyframe_list = platform_alloc(list_bytes, 64, "the keyframe's keypoints");
  void* scratch = nullptr;
  if (extract_sw)
    scratch = at<void>(
        platform_alloc(hoofr_extract_sw_scratch_bytes(camera.width, camera.height, &config), 64,
                       "the CPU's extraction scratch"));
  const uint32_t index_bytes = (cells + 1) * 2u;
  const uint32_t current_index = platform_alloc(index_bytes, 64, "a cell index");
  const uint32_t keyframe_index = platform_alloc(index_bytes, 64, "the keyframe's cell index");
  hoofr_match_result* results = at<hoofr_match_result>(
      platform_alloc(capacity * HOOFR_MATCH_RESULT_BYTES, 64, "the match results"));
  simctrl_match* matches = at<simctrl_match>(
      platform_alloc(capacity * (uint32_t)sizeof(simctrl_match), 64, "the match report"));

  const vdma_s2mm_config capture = {
      buffers, frame_buffers, line_bytes, camera.height, line_bytes, 1, 1, 1};
  const vdma_s2mm_config depth_capture = {
      depth_buffers, frame_buffers, depth_line_bytes, camera.height, depth_line_bytes, 1, 1, 1};
  depth_vdma_reset();
  depth_vdma_s2mm_start(&depth_capture);
  capture_start_frames(&capture);
  if (!extract_sw) {
    dma_reset();
    dma_run(DMA_CHANNEL_S2MM, DMA_CR_IOC_IRQ_EN | DMA_CR_ERR_IRQ_EN, 0);
    hoofr_extract_arm(lists[0], capacity);
    hoofr_extract_start(&config, HOOFR_EXTRACT_CONTROL_IRQ_OVERFLOW);
  }

  unsigned frame = 0, next_unreported = 0, skipped = 0, lost = 0;
  hoofr_match_table keyframe = {keyframe_list, keyframe_index, 0};
  for (unsigned processed = 0;; ++processed) {
    uint32_t list = 0;
    unsigned count = 0, dropped = 0;
    simctrl(SIMCTRL_STAGE_BEGIN, SIMCTRL_STAGE_EXTRACT);
    if (!extract_sw) {
      trace_begin(1, "wait for the IP's list");
      wait_for_interrupt_count(&lists_done, (int)processed + 1, kWakeups);
      trace_end(1);
      list = lists[processed % kLists];
      const hoofr_record* end = hoofr_extract_list_end(list);
      hoofr_extract_arm(lists[(processed + 1) % kLists], capacity);
      if (dma_errors || !end) {
        printf("frontend: list %u: no end record (DMA status 0x%08x)\n", processed,
               (unsigned)dma_status(DMA_CHANNEL_S2MM));
        return 1;
      }
      frame = end->u.end.frame;
      count = end->u.end.keypoints;
      dropped = end->u.end.dropped + end->u.end.lost;
      if (frame != processed) {
        printf("frontend: list %u is of camera frame %u: a frame was missed\n", processed, frame);
        return 1;
      }
    } else {
      trace_begin(1, "wait for the frame");
      wait_for_interrupt_count(&vdma_frames, (int)frame + 1, kWakeups);
      trace_end(1);
      if (drop_late_frames && vdma_frames - 1 > (int)frame)
        frame = (unsigned)vdma_frames - 1; /* the newest */
      list = lists[0];
      trace_begin(2, "extract (CPU)");
      const hoofr_extract_result r =
          hoofr_extract_sw(at<const uint8_t>(buffers[frame % frame_buffers]), camera.width,
                           camera.height, line_bytes, &config, scratch, at<hoofr_record>(list));
      trace_end(2);
      /* Frame f + N goes into frame f's buffer once frame f + N - 1 is done. */
      if (vdma_frames > (int)(frame + frame_buffers - 1)) {
        printf(
            "frontend: frame %u was overwritten before its extraction ended (%u frame "
            "buffers, the camera is at frame %d)\n",
            frame, frame_buffers, vdma_frames);
        return 1;
      }
      count = r.keypoints;
      dropped = r.dropped;
    }
    stage_end(SIMCTRL_STAGE_EXTRACT, frame);
    for (; next_unreported < frame; ++next_unreported, ++skipped) frame_done(next_unreported, 0, 0);
    next_unreported = frame + 1;
    report(SIMCTRL_REPORT_KEYPOINTS, frame, list, count);

    const hoofr_record* records = at<const hoofr_record>(list);
    uint16_t* index = at<uint16_t>(current_index);
    if (hoofr_cell_index(records, count, cells, index) != 0) {
      printf("frontend: frame %u: the keypoints are not in cell order\n", frame);
      return 1;
    }
    const hoofr_match_table current = {list, current_index, count};

    // Matching: the keyframe's keypoints (the queries) against this frame's.
    unsigned accepted = 0;
    const bool have_keyframe = tracker.has_keyframe();
    if (have_keyframe) {
      simctrl(SIMCTRL_STAGE_BEGIN, SIMCTRL_STAGE_MATCH);
      if (!match_sw) {
        trace_begin(3, "wait for the matcher");
        const int target = matches_done + 1;
        hoofr_match_start(config.cells_x, config.cells_y, &keyframe, &current, address_of(results),
                          1);
        wait_for_interrupt_count(&matches_done, target, kWakeups);
        trace_end(3);
        if (hoofr_match_status() & HOOFR_MATCH_STATUS_ERROR) {
          printf("frontend: frame %u: the matcher stopped with error %u at 0x%08x\n", frame,
                 (unsigned)hoofr_match_error(), (unsigned)hoofr_match_error_address());
          return 1;
        }
      } else {
        trace_begin(3, "match (CPU)");
        hoofr_match_sw(at<const hoofr_record>(keyframe.records), at<const uint16_t>(keyframe.index),
                       records, index, config.cells_x, config.cells_y, results);
        trace_end(3);
      }
      for (unsigned q = 0; q < keyframe.count; ++q) {
        const hoofr_match_result& r = results[q];
        const bool ok = r.best_index != HOOFR_MATCH_NONE && r.best_distance <= max_distance &&
                        (r.second_distance == HOOFR_MATCH_NONE ||
                         100u * r.best_distance < ratio * r.second_distance);
        matches[q] = {static_cast<uint16_t>(q),
                      r.best_index,
                      r.best_distance,
                      r.second_distance,
                      r.candidates,
                      static_cast<uint8_t>(ok),
                      0};
        match_of_keyframe[q] = ok ? r.best_index : slam::kNoMatch;
        accepted += ok;
      }
      stage_end(SIMCTRL_STAGE_MATCH, frame);
      report(SIMCTRL_REPORT_MATCHES, frame, address_of(matches), keyframe.count);
    }

    // The pose: this frame's depth, then the tracker.
    simctrl(SIMCTRL_STAGE_BEGIN, SIMCTRL_STAGE_POSE);
    trace_begin(4, "wait for the depth");
    wait_for_interrupt_count(&depth_frames, (int)frame + 1, kWakeups);
    trace_end(4);
    trace_begin(5, "pose (CPU)");
    for (unsigned i = 0; i < count; ++i) pixels[i] = {records[i].x, records[i].y};
    const slam::DepthImage depth = {at<const uint16_t>(depth_buffers[frame % frame_buffers]),
                                    camera.width, camera.height, camera.width,
                                    1.0 / depth_stream.units_per_metre};
    slam::TrackResult result;
    if (!tracker.track(pixels, count, depth, have_keyframe ? match_of_keyframe : nullptr, frame,
                       &result)) {
      printf("frontend: frame %u: the tracker refused %u keypoints\n", frame, count);
      return 1;
    }
    if (depth_frames > (int)(frame + frame_buffers - 1)) {
      printf("frontend: frame %u's depth was overwritten before its pose was done\n", frame);
      return 1;
    }
    if (result.keyframe) {
      memcpy(at<void>(keyframe_list), records, count * HOOFR_RECORD_BYTES);
      memcpy(at<void>(keyframe_index), index, index_bytes);
      keyframe.count = count;
    }
    trace_end(5);
    pose_report.frame = frame;
    pose_report.flags =
        (result.lost ? SIMCTRL_POSE_LOST : 0u) | (result.keyframe ? SIMCTRL_POSE_KEYFRAME : 0u);
    pose_report.correspondences = result.correspondences;
    pose_report.inliers = result.inliers;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        pose_report.rotation[3 * r + c] = result.world_from_camera.R(r, c);
      pose_report.translation[r] = result.world_from_camera.t(r);
    }
    report(SIMCTRL_REPORT_POSE, frame, address_of(&pose_report), 1);
    stage_end(SIMCTRL_STAGE_POSE, frame);
    frame_done(frame, true, accepted);
    lost += result.lost;

    printf("frame %u: %u keypoints, %u matches, %u inliers, at (%ld, %ld, %ld) mm%s%s", frame,
           count, accepted, result.inliers, millimetres(result.world_from_camera.t.x()),
           millimetres(result.world_from_camera.t.y()), millimetres(result.world_from_camera.t.z()),
           result.keyframe ? ", keyframe" : "", result.lost ? ", tracking lost" : "");
    if (dropped) printf(" (%u keypoints dropped)", dropped);
    if (skipped) printf(", %u frames skipped so far", skipped);
    printf("\n");
    if (extract_sw) ++frame;
  }
}
