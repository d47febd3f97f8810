// The RGB-D front end's tracking (the firmware's `frontend` app and its host
// tests share it): each frame's matches against the keyframe become
// correspondences (the keyframe's back-projected points, the current pixels
// and depths), estimate_pose gives the current camera against the keyframe,
// and the chain world <- keyframe <- current gives the trajectory (the first
// frame's camera is the world).
//
// The keyframe rule: the current frame becomes the keyframe when it has
// moved more than `keyframe_translation` or turned more than
// `keyframe_rotation_cos` from it, when fewer than `keyframe_inlier_ratio`
// of the keyframe's points with depth are still inliers, or when the next
// frame would be out of the matcher's reach: the inliers' mean image motion
// from the keyframe, plus the last frame's step of it (constant velocity),
// above `max_flow_pixels` (the matcher looks for a keypoint in its cell and
// the eight around it, so one cell is the motion it always covers). A camera
// at rest keeps its keyframe, so its pose does not drift.
//
// Tracking lost (no pose: too few correspondences or inliers, or a frame
// without depth): the pose is held (the last one) and the frame flagged. A
// lost frame with min_inliers keypoints with depth becomes the keyframe, so
// tracking resumes from there; one without keeps the keyframe, so a single
// bad frame (its depth all zeros, an image without keypoints) costs only
// itself.
#pragma once

#include <cstdint>

#include "geometry.h"
#include "pose.h"

namespace slam {

constexpr uint16_t kNoMatch = 0xFFFF;

struct Pixel {
  uint16_t x, y;
};

// A 16-bit depth image: `scale` metres per unit (TUM: 1 / 5000), 0: none.
struct DepthImage {
  const uint16_t* pixels = nullptr;
  unsigned width = 0, height = 0, stride = 0;  // stride in pixels
  double scale = 0;

  // The depth at a keypoint in metres, 0 where there is none.
  double at(const Pixel& p) const {
    if (p.x >= width || p.y >= height) return 0;
    return pixels[static_cast<unsigned>(p.y) * stride + p.x] * scale;
  }
};

struct TrackerParams {
  PoseParams pose;
  double keyframe_translation = 0.10;            // metres
  double keyframe_rotation_cos = 0.99619469809;  // cos 5 degrees
  double keyframe_inlier_ratio = 0.5;
  double max_flow_pixels = 0;  // 0: no motion rule
};

struct TrackResult {
  Rigid world_from_camera;  // camera to world (held when lost)
  unsigned correspondences = 0, inliers = 0;
  double flow_pixels = 0;  // the inliers' mean image motion from the keyframe
  bool keyframe = false;   // this frame became the keyframe
  bool lost = false;       // no pose for this frame
};

class Tracker {
 public:
  static constexpr unsigned kCapacity = 4096;  // keypoints a keyframe may have

  Tracker(const Camera& camera, const TrackerParams& params) : camera_(camera), params_(params) {}

  // The current frame: its `count` keypoints and depth, and for each of the
  // keyframe's keypoints the index of its accepted match among them (or
  // kNoMatch). The first frame (no keyframe yet) becomes the keyframe at the
  // world's origin. False (nothing changed) for more keypoints than
  // kCapacity or a match index out of range.
  bool track(const Pixel* keypoints, unsigned count, const DepthImage& depth,
             const uint16_t* match_of_keyframe_point, uint32_t frame, TrackResult* result);

  bool has_keyframe() const { return keyframe_set_; }
  unsigned keyframe_points() const { return keyframe_valid_; }

 private:
  void make_keyframe(const Pixel* keypoints, unsigned count, const DepthImage& depth,
                     const Rigid& world_from_camera);

  Camera camera_;
  TrackerParams params_;
  bool keyframe_set_ = false;
  unsigned keyframe_count_ = 0, keyframe_valid_ = 0;
  Vec3 keyframe_points_[kCapacity];
  Pixel keyframe_pixels_[kCapacity];
  double last_flow_ = 0;  // the previous frame's flow from this keyframe (0: it was the keyframe)
  uint8_t keyframe_has_depth_[kCapacity];
  Rigid world_from_keyframe_, world_from_camera_;
  // Per-frame working storage (static size: no heap on the firmware).
  Correspondence correspondences_[kCapacity];
  uint16_t query_of_[kCapacity];  // each correspondence's keyframe keypoint
  uint8_t inlier_[kCapacity];
  uint16_t scratch_[kCapacity];
};

}  // namespace slam
