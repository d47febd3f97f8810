/* Monocular EKF-SLAM with active search (seed 001): the FAST + BRIEF IP
 * gives each frame's corners, the filter (sw/slam/mono_slam.h) predicts
 * where each landmark of its short-term map will be and how uncertain that
 * is, and its n-sigma search window is searched for the landmark's BRIEF
 * descriptor by the correlator IP on the pixel stream (armed between
 * frames) or by the CPU in the frame the VDMA wrote
 * (software.mapping.correlate). The matches update the filter; landmarks
 * out of view or missed too often go; new ones start at FAST corners away
 * from the others. Each frame's pose goes to the platform (trajectory.tum,
 * ate.json: a monocular pose, aligned to the truth by Sim(3)), with the
 * correlations and the landmarks found (correlations.csv, tracks.csv).
 * Settings: software.slam (sim control's PARAM registers); the camera's
 * size, rate and intrinsics from the platform.
 *
 * Phases in the trace (fw slices): correlate wait (hw) or frame wait and
 * correlate (CPU) (sw), update, init, predict, search setup, report.
 *
 * Frames: with the correlator the windows of frame k + 1 must be armed
 * before it starts; the firmware predicts and arms right after frame k's
 * update. Late (the correlator took a later frame), it skips to the frame
 * the results are of and predicts on to it, or with drop_late_frames false
 * ends the run. On the CPU it searches every frame in order from the VDMA's
 * ring, or with drop_late_frames the newest, and ends the run when a frame
 * is overwritten while it is searched.
 *
 * Frames from memory (camera.delivery: memory, the platform's frame store):
 * no live camera; the firmware sends each stored frame through the VDMA's
 * read channel to the IPs once the previous one is processed and the
 * correlator armed, so no frame is ever late; on the CPU the search reads the
 * stored frame while the IP streams it. The run ends after the store's last
 * frame. */
#include <new>

extern "C" {
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "capture.h"
#include "correlator.h"
#include "correlator_sw.h"
#include "dma.h"
#include "fast_brief.h"
#include "gic.h"
#include "needs.h"
#include "platform.h"
#include "simctrl.h"
#include "trace.h"
#include "vdma.h"
}

#include "sw/slam/mono_slam.h"

SLAMVP_NEEDS("vdma");
SLAMVP_NEEDS("fast_brief");
SLAMVP_NEEDS("dma");
SLAMVP_NEEDS_WHEN("correlator", "correlate", "hw");
SLAMVP_REPORTS_POSES();
SLAMVP_SENDS_STORED_FRAMES();

namespace {

constexpr unsigned kMaxBuffers = 32;  // frames in the VDMA's ring, lists in the DMA's
constexpr unsigned kMaxCorners = 2048;
constexpr unsigned kWakeups = 100000000u;

enum TraceTrack : unsigned { kPredict = 1, kSearchSetup, kCorrelate, kUpdate, kInit, kReport };

unsigned capacity;   // list records, end record included
unsigned list_ring;  // lists in the ring: as many as frame buffers (the CPU may lag that far)
uint32_t lists[kMaxBuffers];
volatile int vdma_frames, lists_done, correlations_done, errors;
volatile uint32_t list_frame[kMaxBuffers];

void on_vdma(unsigned) {
  if (capture_vdma_interrupt() & VDMA_SR_FRMCNT_IRQ) ++vdma_frames;
}

void on_dma(unsigned) {
  const uint32_t status = capture_list_interrupt();
  if (status & DMA_SR_ERR_IRQ) ++errors;
  if (!(status & DMA_SR_IOC_IRQ)) return;
  const unsigned b = static_cast<unsigned>(lists_done) % list_ring;
  const fast_brief_record* end = fast_brief_list_end(lists[b]);
  list_frame[b] = end ? end->u.end.frame : 0xFFFFFFFFu;
  ++lists_done;
  fast_brief_arm(lists[static_cast<unsigned>(lists_done) % list_ring], capacity);
}

void on_correlator(unsigned) {
  correlator_clear_irq(correlator_irq_status());
  ++correlations_done;
}

uint32_t address_of(const void* p) {
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(p));
}

/* The IP's list of `frame` in the ring (its feature count in *count), or
 * null once it has been overwritten or a DMA error stopped the lists. */
const fast_brief_record* wait_for_list(unsigned frame, unsigned* count) {
  for (;;) {
    for (unsigned b = 0; b < list_ring; ++b) {
      if (list_frame[b] != frame) continue;
      const fast_brief_record* list =
          reinterpret_cast<const fast_brief_record*>(static_cast<uintptr_t>(lists[b]));
      unsigned n = 0;
      while (list[n].kind == FAST_BRIEF_KIND_FEATURE) ++n;
      *count = n;
      return list;
    }
    if (errors || lists_done > static_cast<int>(frame + list_ring)) return nullptr;
    wait_for_interrupt_count(&lists_done, lists_done + 1, kWakeups);
  }
}

alignas(slam::MonoSlam) unsigned char slam_storage[sizeof(slam::MonoSlam)];
correlator_slot slots[slam::kMaxLandmarks];
struct correlator_result results[slam::kMaxLandmarks];
slam::Correlation correlations[slam::kMaxLandmarks];
slam::Outcome outcomes[slam::kMaxLandmarks];
slam::Corner corners[kMaxCorners];
simctrl_correlation correlation_rows[slam::kMaxLandmarks];
simctrl_track landmark_rows[2 * slam::kMaxLandmarks];
simctrl_pose pose_report;

/* The slots of the landmarks' windows (a landmark without one: disabled). */
void set_slots(const slam::MonoSlam& s) {
  for (int i = 0; i < slam::kMaxLandmarks; ++i) {
    correlator_slot& slot = slots[i];
    if (i >= s.landmarks() || !s.window(i).valid()) {
      slot.enabled = 0;
      continue;
    }
    const slam::SearchWindow& w = s.window(i);
    slot.x0 = w.x0;
    slot.y0 = w.y0;
    slot.x1 = w.x1;
    slot.y1 = w.y1;
    slot.enabled = 1;
    memcpy(slot.descriptor, s.descriptor(i), slam::kDescriptorBytes);
  }
}

long millimetres(double metres) {
  return static_cast<long>(metres * 1000.0 + (metres < 0 ? -0.5 : 0.5));
}

}  // namespace

int main() {
  const bool correlate_sw = (simctrl_read(SIMCTRL_MAPPING) & SIMCTRL_MAPPING_CORRELATE_SW) != 0;
  slam::MonoSlamParams params;
  params.max_landmarks = static_cast<int>(simctrl_param(SIMCTRL_PARAM_SLAM_MAX_LANDMARKS));
  params.max_updates = static_cast<int>(simctrl_param(SIMCTRL_PARAM_SLAM_MAX_UPDATES));
  params.max_window_half = static_cast<int>(simctrl_param(SIMCTRL_PARAM_SLAM_MAX_WINDOW));
  params.max_distance = simctrl_param(SIMCTRL_PARAM_SLAM_MAX_DISTANCE);
  params.max_misses = static_cast<int>(simctrl_param(SIMCTRL_PARAM_SLAM_MAX_MISSES));
  params.min_separation = static_cast<int>(simctrl_param(SIMCTRL_PARAM_SLAM_MIN_SEPARATION));
  params.search_sigma = simctrl_param_double(SIMCTRL_PARAM_SLAM_SEARCH_SIGMA_LO);
  params.known_depth = simctrl_param_double(SIMCTRL_PARAM_SLAM_KNOWN_DEPTH_LO);
  params.known_depth_sigma = simctrl_param_double(SIMCTRL_PARAM_SLAM_KNOWN_DEPTH_SIGMA_LO);
  params.inverse_depth_sigma = simctrl_param_double(SIMCTRL_PARAM_SLAM_RHO_SIGMA_LO);
  params.linearity_threshold = simctrl_param_double(SIMCTRL_PARAM_SLAM_LINEARITY_LO);
  params.filter.linear_acceleration_sigma =
      simctrl_param_double(SIMCTRL_PARAM_SLAM_ACCELERATION_LO);
  params.filter.angular_acceleration_sigma = simctrl_param_double(SIMCTRL_PARAM_SLAM_ANGULAR_LO);
  params.filter.pixel_sigma = simctrl_param_double(SIMCTRL_PARAM_SLAM_PIXEL_SIGMA_LO);
  const bool drop_late = simctrl_param(SIMCTRL_PARAM_SLAM_DROP_LATE_FRAMES) != 0;
  const unsigned frame_buffers = simctrl_param(SIMCTRL_PARAM_SLAM_FRAME_BUFFERS);
  if (!fast_brief_present() || (!correlate_sw && !correlator_present())) {
    printf("slam_ekf: the FAST + BRIEF IP%s is missing\n",
           correlate_sw ? "" : " or the correlator");
    return 1;
  }
  if (frame_buffers < 3 || frame_buffers > kMaxBuffers) {
    printf("slam_ekf: %u frame buffers: 3 to %u\n", frame_buffers, kMaxBuffers);
    return 1;
  }
  if (params.max_landmarks > slam::kMaxLandmarks) params.max_landmarks = slam::kMaxLandmarks;
  if (!correlate_sw && static_cast<unsigned>(params.max_landmarks) > correlator_cores()) {
    printf("slam_ekf: %u landmarks at most: the correlator has %u cores\n",
           static_cast<unsigned>(params.max_landmarks), correlator_cores());
    params.max_landmarks = static_cast<int>(correlator_cores());
  }
  fast_brief_config config;
  fast_brief_read_config(&config);
  capacity = config.max_features + 1;
  const struct platform_camera camera = platform_camera("slam_ekf");
  const struct platform_intrinsics k = platform_intrinsics("slam_ekf");
  // The frame period the filter predicts over (the camera's nominal rate).
  const double period = 1000.0 / camera.fps_milli;
  slam::MonoSlam& slam = *new (slam_storage) slam::MonoSlam(
      slam::Camera{k.fx, k.fy, k.cx, k.cy}, static_cast<int>(camera.width),
      static_cast<int>(camera.height), params);
  printf(
      "slam_ekf: correlation on the %s; %d landmarks, %d updates, %g-sigma windows (half %d px at "
      "most), distance %u; first landmarks at %g m; %s\n",
      correlate_sw ? "CPU" : "IP", params.max_landmarks, params.max_updates, params.search_sigma,
      params.max_window_half, params.max_distance, params.known_depth,
      drop_late ? "late frames dropped" : "every frame in order");

  gic_init();
  gic_register(SLAMVP_IRQ_VDMA, on_vdma, 0x80);
  gic_register(SLAMVP_IRQ_AXI_DMA_2, on_dma, 0x40); /* re-arm before the next list comes */
  gic_register(SLAMVP_IRQ_CORRELATOR, on_correlator, 0x80);
  gic_enable(SLAMVP_IRQ_VDMA);
  gic_enable(SLAMVP_IRQ_AXI_DMA_2);
  gic_enable(SLAMVP_IRQ_CORRELATOR);
  irq_enable();

  const uint32_t line_bytes = camera.width * camera.bytes_per_pixel;
  const struct platform_frame_store store = platform_frame_store();
  const bool from_memory = store.frames > 0;
  const uint32_t stride = from_memory ? store.line_stride : line_bytes;
  static uint32_t buffers[kMaxBuffers];
  for (unsigned i = 0; !from_memory && i < frame_buffers; ++i)
    buffers[i] = platform_alloc(line_bytes * camera.height, 4096, "a frame buffer");
  // Where frame f's pixels are: the store's frame, or its buffer in the VDMA's ring.
  auto frame_pixels = [&](unsigned f) {
    return reinterpret_cast<const uint8_t*>(static_cast<uintptr_t>(
        from_memory ? store.base + f * store.frame_stride : buffers[f % frame_buffers]));
  };
  // From memory: frame f out to the IPs through the VDMA's read channel.
  auto send_frame = [&](unsigned f) {
    if (vdma_mm2s_send(store.base + f * store.frame_stride, line_bytes, camera.height, stride, 0) !=
        0) {
      printf("slam_ekf: frame %u: the VDMA's read channel is still sending a frame\n", f);
      return false;
    }
    return true;
  };
  list_ring = frame_buffers;
  for (unsigned b = 0; b < list_ring; ++b) {
    lists[b] = platform_alloc(capacity * FAST_BRIEF_RECORD_BYTES, 64, "a feature list");
    list_frame[b] = 0xFFFFFFFFu;
  }
  if (from_memory) {
    vdma_reset();
  } else {
    const vdma_s2mm_config capture = {
        buffers, frame_buffers, line_bytes, camera.height, line_bytes, 1, 1, 1};
    capture_start_frames(&capture);
  }
  CAPTURE_START_LISTS(lists[0], capacity, &config, 0);
  if (from_memory && !send_frame(0)) return 1;

  int armed = 0;          // correlator armings, each ending in a DONE interrupt
  unsigned frame = 0;     // the frame being processed
  unsigned planned = 0;   // the frame the filter was predicted to
  unsigned reported = 0;  // frames below it have been reported done or skipped
  unsigned skipped = 0;
  for (;;) {
    // The frame's results: the correlator's (hw), or the pixels in DDR (sw).
    bool searched = slam.landmarks() > 0;
    // The wait (for the correlator's results, or the frame in DDR), then on
    // the CPU its own search, each a slice of its own.
    trace_begin(kCorrelate, correlate_sw ? "frame wait" : "correlate wait");
    if (searched && !correlate_sw) {
      wait_for_interrupt_count(&correlations_done, armed, kWakeups);
      frame = correlator_frame();
    } else {
      // From memory the frame is there already; from the camera, in the ring once written.
      if (!from_memory)
        wait_for_interrupt_count(&vdma_frames, static_cast<int>(planned) + 1, kWakeups);
      frame = planned;
      if (drop_late && vdma_frames - 1 > static_cast<int>(planned))
        frame = static_cast<unsigned>(vdma_frames) - 1;
    }
    if (frame != planned) {
      if (!drop_late) {
        printf(
            "slam_ekf: frame %u: the search was set up for frame %u (too late to arm the "
            "correlator)\n",
            frame, planned);
        return 1;
      }
      // Late: the windows were for an earlier frame; the filter goes on to
      // this one (the gate is its own).
      slam.predict((frame - planned) * period);
      slam.search_windows();
      if (correlate_sw) set_slots(slam);  // the IP searched the windows it was armed with
    }
    trace_end(kCorrelate);
    if (searched) {
      if (!correlate_sw) {
        for (int i = 0; i < slam.landmarks(); ++i) correlator_result(i, &results[i]);
      } else {
        trace_begin(kCorrelate, "correlate (CPU)");
        correlator_sw_search(frame_pixels(frame), camera.width, camera.height, stride, slots,
                             static_cast<unsigned>(slam.landmarks()), results);
        if (vdma_frames > static_cast<int>(frame + frame_buffers - 1)) {
          printf("slam_ekf: frame %u was overwritten while it was searched (%u frame buffers)\n",
                 frame, frame_buffers);
          return 1;
        }
        trace_end(kCorrelate);
      }
    }
    unsigned corner_count = 0;
    const fast_brief_record* list = wait_for_list(frame, &corner_count);
    if (!list) {
      if (lists_done > 0 && frame == 0 && !errors) {
        printf(
            "slam_ekf: the FAST + BRIEF IP's first list is of frame %u, not 0: it was armed "
            "after frame 0 had begun (a later camera.start)\n",
            static_cast<unsigned>(list_frame[0]));
        return 1;
      }
      printf("slam_ekf: no feature list for frame %u (overwritten, or a DMA error)\n", frame);
      return 1;
    }
    for (unsigned f = reported; f < frame; ++f, ++skipped) simctrl_frame_done(f, 0, 0);
    simctrl_report(SIMCTRL_REPORT_FEATURES, frame, address_of(list), corner_count);

    // The update, then new landmarks.
    trace_begin(kUpdate, "update");
    const int searched_landmarks = slam.landmarks();
    uint32_t ids[slam::kMaxLandmarks];
    for (int i = 0; i < searched_landmarks; ++i) {
      ids[i] = slam.landmark_id(i);
      const struct correlator_result& r = results[i];
      const bool in_window = slots[i].enabled != 0;
      correlations[i] = slam::Correlation{in_window && r.valid != 0, r.distance, r.x, r.y};
      correlation_rows[i] = simctrl_correlation{
          static_cast<uint16_t>(i), static_cast<uint16_t>(in_window ? r.distance : 0),
          static_cast<int16_t>(in_window ? r.x : 0), static_cast<int16_t>(in_window ? r.y : 0),
          static_cast<uint32_t>(in_window && r.valid)};
    }
    const slam::FrameResult result = slam.correct(correlations, outcomes);
    trace_end(kUpdate);
    trace_begin(kInit, "init");
    const unsigned n = corner_count < kMaxCorners ? corner_count : kMaxCorners;
    for (unsigned c = 0; c < n; ++c)
      corners[c] = slam::Corner{list[c].x, list[c].y, list[c].score, list[c].u.descriptor};
    const int added = slam.add_landmarks(corners, static_cast<int>(n));
    trace_end(kInit);
    const slam::Rigid pose = slam.pose();  // the frame's (before the next prediction)

    // The next frame's windows; on the correlator, armed before it starts.
    trace_begin(kPredict, "predict");
    slam.predict(period);
    trace_end(kPredict);
    trace_begin(kSearchSetup, "search setup");
    slam.search_windows();
    set_slots(slam);
    if (!correlate_sw && slam.landmarks() > 0) {
      for (unsigned i = 0; i < static_cast<unsigned>(params.max_landmarks); ++i)
        correlator_load(i, &slots[i]);
      correlator_arm(CORR_CONTROL_IRQ_DONE);
      ++armed;
    }
    trace_end(kSearchSetup);
    const bool last_stored = from_memory && frame + 1 >= store.frames;
    if (from_memory && !last_stored && !send_frame(frame + 1)) return 1;

    trace_begin(kReport, "report");
    unsigned rows = 0;
    for (int i = 0; i < searched_landmarks; ++i)
      if (outcomes[i] == slam::Outcome::kUsed || outcomes[i] == slam::Outcome::kFound)
        landmark_rows[rows++] = simctrl_track{ids[i], static_cast<int16_t>(results[i].x),
                                              static_cast<int16_t>(results[i].y),
                                              static_cast<uint16_t>(results[i].distance), 0};
    if (searched_landmarks > 0)
      simctrl_report(SIMCTRL_REPORT_CORRELATIONS, frame, address_of(correlation_rows),
                     static_cast<unsigned>(searched_landmarks));
    simctrl_report(SIMCTRL_REPORT_TRACKS, frame, address_of(landmark_rows), rows);
    pose_report.frame = frame;
    // Lost: landmarks were searched and none could be used (the pose is the
    // prediction's).
    pose_report.flags =
        SIMCTRL_POSE_SCALE_FREE | (searched && result.used == 0 ? SIMCTRL_POSE_LOST : 0u);
    pose_report.correspondences = static_cast<uint32_t>(result.found);
    pose_report.inliers = static_cast<uint32_t>(result.used);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) pose_report.rotation[3 * r + c] = pose.R(r, c);
      pose_report.translation[r] = pose.t(r);
    }
    simctrl_report(SIMCTRL_REPORT_POSE, frame, address_of(&pose_report), 1);
    simctrl_frame_done(frame, 1, static_cast<unsigned>(result.found));
    trace_end(kReport);
    printf(
        "frame %u: %d searched, %d found, %d used, %d deleted, %d new, %d landmarks at (%ld, "
        "%ld, %ld) mm%s\n",
        frame, result.searched, result.found, result.used, result.deleted, added, slam.landmarks(),
        millimetres(pose.t.x()), millimetres(pose.t.y()), millimetres(pose.t.z()),
        result.update_refused ? ", update refused" : "");
    reported = frame + 1;
    planned = frame + 1;
    if (last_stored) {
      printf("slam_ekf: the frame store's %u frames are done\n", store.frames);
      return 0;
    }
  }
}
