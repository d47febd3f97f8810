/* The RGB-D HOOFR front end (seed 000) per frame: keypoints (the HOOFR
 * extractor IP or the CPU), matching against the keyframe's keypoints (the
 * HOOFR matcher IP or the CPU), the threshold and ratio test, then the pose
 * on the CPU (sw/slam: the keyframe's points back-projected with its depth,
 * RANSAC over 3-D-3-D samples, Gauss-Newton on the reprojection and depth
 * errors), as software.mapping.{hoofr_extract,hoofr_match} say. Each frame's
 * pose (camera to world; the first frame's camera is the world) goes to the
 * platform (trajectory.tum, frames.csv), with its keypoints and matches.
 *
 * Extraction and matching are sw/pipeline/hoofr_pipeline.h's (the hoofr
 * app's); the frame ring has software.frontend.frame_buffers buffers and
 * CPU extraction takes the newest frame or, with drop_late_frames false,
 * every frame in order. The depth stream comes through the second VDMA
 * (platform.depth_vdma) into a ring as deep beside the grey one; the pose
 * stage waits for its frame's depth. The keyframe's keypoint records and
 * cell index are copied when a frame becomes the keyframe (the list buffers
 * are reused). A frame without a pose keeps the last pose and is reported
 * lost (sw/slam/tracker.h). Sizes and the camera model are the platform's;
 * a frame or its depth overwritten before the CPU is done with it ends the
 * run with exit code 1 and the reason. */
#include <new>

extern "C" {
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "gic.h"
#include "hoofr_match_sw.h"
#include "hoofr_pipeline.h"
#include "needs.h"
#include "simctrl.h"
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
SLAMVP_REPORTS_POSES();

static_assert(HOOFR_MATCH_NONE == slam::kNoMatch, "the matcher's no-match is the tracker's");

namespace {

constexpr unsigned kWakeups = 100000000u;

volatile int depth_frames;

void on_depth_vdma(unsigned) {
  const uint32_t status = depth_vdma_s2mm_status();
  depth_vdma_s2mm_clear(status & (VDMA_SR_FRMCNT_IRQ | VDMA_SR_ERR_IRQ));
  if (status & VDMA_SR_FRMCNT_IRQ) ++depth_frames;
}

uint32_t address_of(const void* p) {
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(p));
}

template <class T>
T* at(uint32_t address) {
  return reinterpret_cast<T*>(static_cast<uintptr_t>(address));
}

hoofr_pipeline pipeline;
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
  hoofr_pipeline* p = &pipeline;
  hoofr_pipeline_init(p, "frontend", simctrl_param(SIMCTRL_PARAM_FRONTEND_FRAME_BUFFERS),
                      simctrl_param(SIMCTRL_PARAM_FRONTEND_DROP_LATE_FRAMES) != 0);
  const hoofr_extract_config& config = p->config;
  if (config.max_keypoints > slam::Tracker::kCapacity) {
    printf("frontend: max_keypoints %u is more than the tracker holds (%u)\n",
           (unsigned)config.max_keypoints, slam::Tracker::kCapacity);
    return 1;
  }
  const struct platform_camera& camera = p->camera;
  const struct platform_depth depth_stream = platform_depth("frontend");

  slam::TrackerParams params;
  params.pose.hypotheses = simctrl_param(SIMCTRL_PARAM_FRONTEND_HYPOTHESES);
  params.pose.confidence = simctrl_param_double(SIMCTRL_PARAM_FRONTEND_CONFIDENCE_LO);
  params.pose.min_inliers = simctrl_param(SIMCTRL_PARAM_FRONTEND_MIN_INLIERS);
  params.pose.min_inlier_ratio = simctrl_param_double(SIMCTRL_PARAM_FRONTEND_INLIER_RATIO_LO);
  params.pose.inlier_pixels = simctrl_param_double(SIMCTRL_PARAM_FRONTEND_INLIER_PIXELS_LO);
  params.keyframe_translation = simctrl_param_double(SIMCTRL_PARAM_FRONTEND_KEYFRAME_METRES_LO);
  params.keyframe_rotation_cos = simctrl_param_double(SIMCTRL_PARAM_FRONTEND_KEYFRAME_COS_LO);
  params.keyframe_inlier_ratio = simctrl_param_double(SIMCTRL_PARAM_FRONTEND_KEYFRAME_RATIO_LO);
  // The matcher's reach, one extractor cell (the grid spans the frame less
  // the extractor's border each side), in the smaller of its two sizes.
  const double cell_width = double(camera.width - 2 * config.border) / config.cells_x;
  const double cell_height = double(camera.height - 2 * config.border) / config.cells_y;
  params.max_flow_pixels = simctrl_param_double(SIMCTRL_PARAM_FRONTEND_FLOW_CELLS_LO) *
                           (cell_width < cell_height ? cell_width : cell_height);
  const slam::Camera model{depth_stream.fx, depth_stream.fy, depth_stream.cx, depth_stream.cy};
  slam::Tracker& tracker = *new (tracker_storage) slam::Tracker(model, params);
  printf(
      "frontend: extraction on the %s, matching on the %s; %ux%u cells, max %u keypoints; "
      "%u RANSAC samples at most, %u inliers at least; depth %u per metre; %u frame buffers%s\n",
      p->extract_sw ? "CPU" : "IP", p->match_sw ? "CPU" : "IP", (unsigned)config.cells_x,
      (unsigned)config.cells_y, (unsigned)config.max_keypoints, params.pose.hypotheses,
      params.pose.min_inliers, depth_stream.units_per_metre, p->frame_buffers,
      p->drop_late_frames ? "" : ", every frame in order");

  gic_register(SLAMVP_IRQ_DEPTH_VDMA, on_depth_vdma, 0x80);
  gic_enable(SLAMVP_IRQ_DEPTH_VDMA);
  const uint32_t depth_line_bytes = camera.width * 2u;
  static uint32_t depth_buffers[HOOFR_PIPELINE_MAX_BUFFERS];
  for (unsigned i = 0; i < p->frame_buffers; ++i)
    depth_buffers[i] = platform_alloc(depth_line_bytes * camera.height, 4096, "a depth buffer");
  const uint32_t list_bytes = p->capacity * HOOFR_RECORD_BYTES;
  const uint32_t keyframe_list = platform_alloc(list_bytes, 64, "the keyframe's keypoints");
  const uint32_t index_bytes = (p->cells + 1) * 2u;
  const uint32_t current_index = platform_alloc(index_bytes, 64, "a cell index");
  const uint32_t keyframe_index = platform_alloc(index_bytes, 64, "the keyframe's cell index");
  irq_enable();
  const vdma_s2mm_config depth_capture = {
      depth_buffers, p->frame_buffers, depth_line_bytes, camera.height, depth_line_bytes, 1, 1, 1};
  depth_vdma_reset();
  depth_vdma_s2mm_start(&depth_capture);
  hoofr_pipeline_start(p);

  hoofr_match_table keyframe = {keyframe_list, keyframe_index, 0};
  for (;;) {
    const hoofr_frame f = hoofr_pipeline_extract(p);
    const hoofr_record* records = at<const hoofr_record>(f.list);
    uint16_t* index = at<uint16_t>(current_index);
    if (hoofr_cell_index(records, f.count, p->cells, index) != 0) {
      printf("frontend: frame %u: the keypoints are not in cell order\n", f.frame);
      return 1;
    }
    const hoofr_match_table current = {f.list, current_index, f.count};
    // Matching: the keyframe's keypoints (the queries) against this frame's.
    const bool have_keyframe = tracker.has_keyframe();
    const unsigned accepted =
        have_keyframe ? hoofr_pipeline_match(p, &keyframe, &current, f.frame, match_of_keyframe)
                      : 0;

    // The pose: this frame's depth, then the tracker.
    simctrl_stage_begin(SIMCTRL_STAGE_POSE);
    trace_begin(4, "wait for the depth");
    wait_for_interrupt_count(&depth_frames, (int)f.frame + 1, kWakeups);
    trace_end(4);
    trace_begin(5, "pose (CPU)");
    for (unsigned i = 0; i < f.count; ++i) pixels[i] = {records[i].x, records[i].y};
    const slam::DepthImage depth = {at<const uint16_t>(depth_buffers[f.frame % p->frame_buffers]),
                                    camera.width, camera.height, camera.width,
                                    1.0 / depth_stream.units_per_metre};
    slam::TrackResult result;
    if (!tracker.track(pixels, f.count, depth, have_keyframe ? match_of_keyframe : nullptr, f.frame,
                       &result)) {
      printf("frontend: frame %u: the tracker refused %u keypoints\n", f.frame, f.count);
      return 1;
    }
    if (depth_frames > (int)(f.frame + p->frame_buffers - 1)) {
      printf(
          "frontend: frame %u's depth was overwritten before its pose was done (%u frame "
          "buffers)\n",
          f.frame, p->frame_buffers);
      return 1;
    }
    if (result.keyframe) {
      memcpy(at<void>(keyframe_list), records, f.count * HOOFR_RECORD_BYTES);
      memcpy(at<void>(keyframe_index), index, index_bytes);
      keyframe.count = f.count;
    }
    trace_end(5);
    pose_report.frame = f.frame;
    pose_report.flags =
        (result.lost ? SIMCTRL_POSE_LOST : 0u) | (result.keyframe ? SIMCTRL_POSE_KEYFRAME : 0u);
    pose_report.correspondences = result.correspondences;
    pose_report.inliers = result.inliers;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        pose_report.rotation[3 * r + c] = result.world_from_camera.R(r, c);
      pose_report.translation[r] = result.world_from_camera.t(r);
    }
    simctrl_report(SIMCTRL_REPORT_POSE, f.frame, address_of(&pose_report), 1);
    simctrl_stage_end(SIMCTRL_STAGE_POSE, f.frame);
    hoofr_pipeline_frame_done(p, f.frame, accepted);

    const slam::Vec3& t = result.world_from_camera.t;
    printf("frame %u: %u keypoints, %u matches, %u inliers, at (%ld, %ld, %ld) mm%s%s", f.frame,
           f.count, accepted, result.inliers, millimetres(t.x()), millimetres(t.y()),
           millimetres(t.z()), result.keyframe ? ", keyframe" : "",
           result.lost ? ", tracking lost" : "");
    if (f.dropped) printf(" (%u keypoints dropped)", f.dropped);
    if (p->skipped) printf(", %u frames skipped so far", p->skipped);
    printf("\n");
  }
}
