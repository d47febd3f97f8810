/* Simulation control: how firmware ends the run, learns the scenario's
 * software mapping, and reports its results to the platform's dumps.
 * Writing EXIT ends the simulation with the written value as the firmware's
 * exit code. */
#ifndef SLAMVP_SIMCTRL_REGS_H
#define SLAMVP_SIMCTRL_REGS_H

#define SIMCTRL_EXIT 0x00u    /* write: end the run with this exit code */
#define SIMCTRL_ID 0x04u      /* read: SIMCTRL_ID_VALUE, so firmware can tell it runs on slamvp */
#define SIMCTRL_MAPPING 0x08u /* read: software.mapping, SIMCTRL_MAPPING_* bits */

/* A feature list the firmware got (from the IP or its own extraction):
 * `count` 24-byte feature records (ip/fast_brief/regs.h) at ADDRESS in DDR,
 * for camera frame FRAME. Writing REPORT_COMMIT with SIMCTRL_REPORT_FEATURES
 * hands it over: frames.csv's features and, with run.dump_features,
 * features/frame_NNNNNN.csv. A list the platform cannot read is a bus error. */
#define SIMCTRL_REPORT_FRAME 0x10u
#define SIMCTRL_REPORT_ADDRESS 0x14u
#define SIMCTRL_REPORT_COUNT 0x18u
#define SIMCTRL_REPORT_COMMIT 0x1Cu

/* The end of a frame's processing: writing FRAME_DONE (1: processed, 0:
 * skipped) for camera frame FRAME, with FRAME_MATCHES tracks matched in it,
 * gives frames.csv its t_pose_ns, processed and matches (with a vision IP). */
#define SIMCTRL_FRAME 0x20u
#define SIMCTRL_FRAME_MATCHES 0x24u
#define SIMCTRL_FRAME_DONE 0x28u

/* A stage of a frame's processing, timed by the platform: write its
 * SIMCTRL_STAGE_* id to STAGE_BEGIN when it starts, the frame to STAGE_FRAME
 * and the id to STAGE_END when it ends: metrics' stages.NAME_ms and, with
 * the HOOFR IPs, frames.csv's NAME_ns. */
#define SIMCTRL_STAGE_BEGIN 0x2Cu
#define SIMCTRL_STAGE_FRAME 0x30u
#define SIMCTRL_STAGE_END 0x34u
#define SIMCTRL_STAGE_EXTRACT 0u /* "extract": keypoints of a frame (IP: waiting for its list) */
#define SIMCTRL_STAGE_MATCH 1u   /* "match": matching against the previous frame */
#define SIMCTRL_STAGE_POSE 2u    /* "pose": the frame's pose from its matches */
#define SIMCTRL_STAGES 3u

/* Software parameters (read only): the scenario's software settings in
 * PARAM(n), one row each in PARAM order: its ID, its type (U32: a word, a
 * bool as 0 or 1; F64: an IEEE double in two words, the low word first),
 * the scenario key it comes from and how the platform converts the key's
 * value (AS_IS; PERCENT: x 100, rounded; COS_DEGREES: the cosine of an
 * angle in degrees, so the firmware needs no trigonometry). The platform
 * packs them from this table by key (vp/periph/simctrl/parameters.h); the
 * firmware reads SIMCTRL_PARAM_<ID> (U32) and SIMCTRL_PARAM_<ID>_LO (F64). */
#define SIMCTRL_PARAM(n) (0x40u + 4u * (n))
#define SIMCTRL_PARAMETERS(P)                                                           \
  P(MAX_TRACKS, U32, "software.track.max_tracks", AS_IS)                                \
  P(DROP_LATE_FRAMES, U32, "software.track.drop_late_frames", AS_IS)                    \
  P(WINDOW, U32, "software.track.window", AS_IS)                                        \
  P(MAX_DISTANCE, U32, "software.track.max_distance", AS_IS)                            \
  P(MAX_MISSES, U32, "software.track.max_misses", AS_IS)                                \
  P(MIN_SEPARATION, U32, "software.track.min_separation", AS_IS)                        \
  P(HOOFR_MAX_DISTANCE, U32, "software.hoofr.max_distance", AS_IS)                      \
  P(HOOFR_RATIO_PERCENT, U32, "software.hoofr.ratio", PERCENT)                          \
  P(FRONTEND_HYPOTHESES, U32, "software.frontend.hypotheses", AS_IS)                    \
  P(FRONTEND_MIN_INLIERS, U32, "software.frontend.min_inliers", AS_IS)                  \
  P(FRONTEND_INLIER_PIXELS, F64, "software.frontend.inlier_pixels", AS_IS)              \
  P(FRONTEND_KEYFRAME_METRES, F64, "software.frontend.keyframe_translation_m", AS_IS)   \
  P(FRONTEND_KEYFRAME_COS, F64, "software.frontend.keyframe_rotation_deg", COS_DEGREES) \
  P(FRONTEND_KEYFRAME_RATIO, F64, "software.frontend.keyframe_inlier_ratio", AS_IS)     \
  P(FRONTEND_DROP_LATE_FRAMES, U32, "software.frontend.drop_late_frames", AS_IS)        \
  P(FRONTEND_FRAME_BUFFERS, U32, "software.frontend.frame_buffers", AS_IS)              \
  P(FRONTEND_INLIER_RATIO, F64, "software.frontend.min_inlier_ratio", AS_IS)            \
  P(FRONTEND_FLOW_CELLS, F64, "software.frontend.keyframe_flow_cells", AS_IS)           \
  P(FRONTEND_CONFIDENCE, F64, "software.frontend.ransac_confidence", AS_IS)             \
  P(SLAM_MAX_LANDMARKS, U32, "software.slam.max_landmarks", AS_IS)                      \
  P(SLAM_MAX_UPDATES, U32, "software.slam.max_updates", AS_IS)                          \
  P(SLAM_MAX_WINDOW, U32, "software.slam.max_window", AS_IS)                            \
  P(SLAM_MAX_DISTANCE, U32, "software.slam.max_distance", AS_IS)                        \
  P(SLAM_MAX_MISSES, U32, "software.slam.max_misses", AS_IS)                            \
  P(SLAM_MIN_SEPARATION, U32, "software.slam.min_separation", AS_IS)                    \
  P(SLAM_DROP_LATE_FRAMES, U32, "software.slam.drop_late_frames", AS_IS)                \
  P(SLAM_FRAME_BUFFERS, U32, "software.slam.frame_buffers", AS_IS)                      \
  P(SLAM_SEARCH_SIGMA, F64, "software.slam.search_sigma", AS_IS)                        \
  P(SLAM_KNOWN_DEPTH, F64, "software.slam.known_depth_m", AS_IS)                        \
  P(SLAM_KNOWN_DEPTH_SIGMA, F64, "software.slam.known_depth_sigma_m", AS_IS)            \
  P(SLAM_RHO_SIGMA, F64, "software.slam.inverse_depth_sigma", AS_IS)                    \
  P(SLAM_LINEARITY, F64, "software.slam.linearity_threshold", AS_IS)                    \
  P(SLAM_ACCELERATION, F64, "software.slam.acceleration_sigma", AS_IS)                  \
  P(SLAM_ANGULAR, F64, "software.slam.angular_acceleration_sigma", AS_IS)               \
  P(SLAM_PIXEL_SIGMA, F64, "software.slam.pixel_sigma", AS_IS)                          \
  P(COMPUTE_ROUNDS, U32, "software.compute.rounds", AS_IS)

#define SIMCTRL_PARAM_INDEX_U32(id) SIMCTRL_PARAM_##id,
#define SIMCTRL_PARAM_INDEX_F64(id) SIMCTRL_PARAM_##id##_LO, SIMCTRL_PARAM_##id##_HI,
#define SIMCTRL_PARAM_INDEX(id, type, key, conversion) SIMCTRL_PARAM_INDEX_##type(id)
enum { SIMCTRL_PARAMETERS(SIMCTRL_PARAM_INDEX) SIMCTRL_PARAMS };
#undef SIMCTRL_PARAM_INDEX

/* What the platform is (read only), by SIMCTRL_PLATFORM_* index: the
 * camera's geometry as the VDMA receives it (no firmware has an image size
 * of its own) and the DDR the firmware may use for its buffers (above its
 * own image, SLAMVP_FIRMWARE_BASE/SIZE, to the end of the DDR). */
#define SIMCTRL_PLATFORM(n) (0x140u + 4u * (n)) /* PARAM may grow to 64 */
#define SIMCTRL_PLATFORM_CAMERA_WIDTH 0u        /* active pixels per line */
#define SIMCTRL_PLATFORM_CAMERA_HEIGHT 1u       /* active lines per frame */
#define SIMCTRL_PLATFORM_CAMERA_FORMAT 2u       /* SIMCTRL_FORMAT_* */
#define SIMCTRL_PLATFORM_CAMERA_FPS_MILLI 3u    /* frame rate in mHz (30 fps: 30000) */
#define SIMCTRL_PLATFORM_BUFFER_BASE 4u         /* free DDR for buffers: first byte */
#define SIMCTRL_PLATFORM_BUFFER_SIZE 5u         /* ...and its size in bytes */
#define SIMCTRL_PLATFORM_DEPTH_FORMAT 6u        /* the depth stream: SIMCTRL_FORMAT_*, 0: none */
#define SIMCTRL_PLATFORM_DEPTH_PER_METRE 7u     /* depth units per metre (TUM: 5000) */
/* The camera's intrinsics in pixels (doubles, low word first; all 0: unknown). */
#define SIMCTRL_PLATFORM_FX_LO 8u
#define SIMCTRL_PLATFORM_FY_LO 10u
#define SIMCTRL_PLATFORM_CX_LO 12u
#define SIMCTRL_PLATFORM_CY_LO 14u
/* camera.delivery: memory, the frame store (all 0 with a live camera):
 * frame n at STORE_BASE + n * STORE_FRAME_STRIDE, line y of it STORE_LINE_STRIDE
 * further on; the buffer memory (BUFFER_BASE/SIZE) ends below it. */
#define SIMCTRL_PLATFORM_STORE_BASE 16u
#define SIMCTRL_PLATFORM_STORE_FRAMES 17u
#define SIMCTRL_PLATFORM_STORE_LINE_STRIDE 18u
#define SIMCTRL_PLATFORM_STORE_FRAME_STRIDE 19u
#define SIMCTRL_PLATFORMS 20u
#define SIMCTRL_FORMAT_GREY8 1u   /* one byte per pixel */
#define SIMCTRL_FORMAT_DEPTH16 2u /* 16-bit little-endian depth, 0: no measurement */

#define SIMCTRL_ID_VALUE 0x534C5650u               /* "SLVP" */
#define SIMCTRL_MAPPING_EXTRACT_SW (1u << 0)       /* software.mapping.extract: sw */
#define SIMCTRL_MAPPING_CORRELATE_SW (1u << 1)     /* software.mapping.correlate: sw */
#define SIMCTRL_MAPPING_HOOFR_EXTRACT_SW (1u << 2) /* software.mapping.hoofr_extract: sw */
#define SIMCTRL_MAPPING_HOOFR_MATCH_SW (1u << 3)   /* software.mapping.hoofr_match: sw */
#define SIMCTRL_REPORT_FEATURES 1u
#define SIMCTRL_REPORT_TRACKS 2u       /* COUNT struct simctrl_track records: tracks.csv */
#define SIMCTRL_REPORT_CORRELATIONS 3u /* COUNT struct simctrl_correlation: correlations.csv */
#define SIMCTRL_REPORT_KEYPOINTS 4u    /* COUNT 48-byte HOOFR records: hoofr/frame_NNNNNN.csv */
#define SIMCTRL_REPORT_MATCHES 5u      /* COUNT struct simctrl_match: matches.csv */
#define SIMCTRL_REPORT_POSE 6u         /* one struct simctrl_pose: trajectory.tum, frames.csv */

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). MAPPING, PARAM
 * and PLATFORM take their reset values from the scenario. */
#define SIMCTRL_REGISTERS(R)                                                                   \
  R(EXIT, SIMCTRL_EXIT, 1, 0, RW, 0, 0, "write: end the run with this exit code; reads 0")     \
  R(ID, SIMCTRL_ID, 1, 0, RO, SIMCTRL_ID_VALUE, 0, "\"SLVP\": the firmware runs on slamvp")    \
  R(MAPPING, SIMCTRL_MAPPING, 1, 0, RO, 0, 0, "software.mapping: SIMCTRL_MAPPING_* bits")      \
  R(REPORT_FRAME, SIMCTRL_REPORT_FRAME, 1, 0, WO, 0, 0xFFFFFFFFu, "report: the camera frame")  \
  R(REPORT_ADDRESS, SIMCTRL_REPORT_ADDRESS, 1, 0, WO, 0, 0xFFFFFFFFu, "report: the list")      \
  R(REPORT_COUNT, SIMCTRL_REPORT_COUNT, 1, 0, WO, 0, 0xFFFFFFFFu, "report: its records")       \
  R(REPORT_COMMIT, SIMCTRL_REPORT_COMMIT, 1, 0, WO, 0, 0,                                      \
    "write a SIMCTRL_REPORT_* kind: hand it over")                                             \
  R(FRAME, SIMCTRL_FRAME, 1, 0, WO, 0, 0xFFFFFFFFu, "frame done: the camera frame")            \
  R(FRAME_MATCHES, SIMCTRL_FRAME_MATCHES, 1, 0, WO, 0, 0xFFFFFFFFu, "frame done: its matches") \
  R(FRAME_DONE, SIMCTRL_FRAME_DONE, 1, 0, WO, 0, 0, "write 1 (processed) or 0 (skipped)")      \
  R(STAGE_BEGIN, SIMCTRL_STAGE_BEGIN, 1, 0, WO, 0, 0, "write a SIMCTRL_STAGE_* id: it starts") \
  R(STAGE_FRAME, SIMCTRL_STAGE_FRAME, 1, 0, WO, 0, 0xFFFFFFFFu, "stage: the camera frame")     \
  R(STAGE_END, SIMCTRL_STAGE_END, 1, 0, WO, 0, 0, "write the id: it ends")                     \
  R(PARAM, SIMCTRL_PARAM(0), SIMCTRL_PARAMS, 4, RO, 0, 0,                                      \
    "software.track, .hoofr, .frontend, .slam and .compute, SIMCTRL_PARAM_* order")            \
  R(PLATFORM, SIMCTRL_PLATFORM(0), SIMCTRL_PLATFORMS, 4, RO, 0, 0,                             \
    "camera geometry and model, buffer memory, frame store, SIMCTRL_PLATFORM_* order")

typedef char
    simctrl_params_below_platform[SIMCTRL_PARAM(SIMCTRL_PARAMS) <= SIMCTRL_PLATFORM(0) ? 1 : -1];

#include <stdint.h>
struct simctrl_track { /* 12 bytes, little-endian */
  uint32_t track;      /* the track's id */
  int16_t x, y;        /* where it is in the frame */
  uint16_t distance;   /* the match's Hamming distance (0 in the frame the track starts) */
  uint16_t reserved;
};
struct simctrl_correlation { /* 12 bytes: one slot's result */
  uint16_t slot;
  uint16_t distance;
  int16_t x, y;
  uint32_t valid;
};
struct simctrl_match { /* 12 bytes: one query's match (0xFFFF: none) */
  uint16_t query;      /* its index in the previous frame's keypoints */
  uint16_t best;       /* the best candidate's index in the current frame's */
  uint16_t best_distance, second_distance;
  uint16_t candidates; /* comparisons made */
  uint8_t accepted;    /* 1: passed the threshold and the ratio test */
  uint8_t reserved;
};
#define SIMCTRL_POSE_LOST 1u     /* no pose for the frame: the last one held */
#define SIMCTRL_POSE_KEYFRAME 2u /* the frame became the keyframe */
#define SIMCTRL_POSE_SCALE_FREE                                                            \
  4u                        /* monocular: the map's own scale (the truth aligns by Sim(3)) \
                             */
struct simctrl_pose {       /* 112 bytes: a frame's camera-to-world pose */
  uint32_t frame;           /* camera frame */
  uint32_t flags;           /* SIMCTRL_POSE_* */
  uint32_t correspondences; /* matches with keyframe depth */
  uint32_t inliers;         /* of them, explained by the pose */
  double rotation[9];       /* row-major: p_world = R p_camera + t */
  double translation[3];    /* metres */
};

#endif
