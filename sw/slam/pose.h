// The relative pose of the current frame against the keyframe from matched
// keypoints: RANSAC over minimal 3-D-3-D samples (three matches with depth
// in both frames, Umeyama's alignment), scored by reprojection into the
// current image; then Gauss-Newton on the inliers' reprojection and depth
// errors (a match without current depth still counts by its reprojection),
// the inliers re-chosen with the refined pose between rounds. The sampler is a seeded xorshift32:
// the same matches give the same pose on every run, on the ISS and on the host.
#pragma once

#include <cstdint>

#include "geometry.h"

namespace slam {

struct Correspondence {
  Vec3 reference;    // the keyframe's point, in the keyframe's camera (metres)
  Vec2 pixel;        // the matched keypoint in the current image
  Vec3 current;      // the same point from the current depth, in the current camera
  bool has_current;  // the current frame has depth at `pixel`
};

struct PoseParams {
  unsigned hypotheses = 100;  // RANSAC samples drawn at most
  // ...stopping once a sample of three inliers has been drawn with this
  // probability at the best hypothesis' inlier share w: (1 - w^3)^k <= 1 - confidence.
  double confidence = 0.99;
  double inlier_pixels = 2.0;     // reprojection error of an inlier
  unsigned min_inliers = 12;      // fewer: no pose (tracking lost)
  double min_inlier_ratio = 0.5;  // ...or fewer than this share of the correspondences
  unsigned rounds = 2;            // refinement rounds (inliers re-chosen before each)
  unsigned iterations = 5;        // Gauss-Newton steps per round
  double min_spread = 0.05;       // metres: a sample's points at least this far apart
};

struct PoseEstimate {
  bool ok = false;
  Rigid current_from_reference;  // p_current = R p_reference + t
  unsigned inliers = 0;
  unsigned candidates = 0;  // correspondences with depth in both frames
  unsigned hypotheses = 0;  // RANSAC samples drawn
};

// `inlier` (n flags) receives which correspondences the pose explains;
// `scratch` holds n indices (the sampler's table).
PoseEstimate estimate_pose(const Correspondence* c, unsigned n, const Camera& camera,
                           const PoseParams& params, uint32_t seed, uint8_t* inlier,
                           uint16_t* scratch);

// Gauss-Newton on the flagged correspondences from `pose`: the reprojection
// error into the current image and, where the current frame has depth, the
// depth error (in pixels at the point's distance, fx / z per metre).
// `iterations` steps, each a 6 x 6 normal-equation solve and a left update
// (Cayley rotation, translation). Exposed for tests.
Rigid refine_pose(const Correspondence* c, unsigned n, const uint8_t* use, const Camera& camera,
                  Rigid pose, unsigned iterations);

// How many correspondences `pose` reprojects within `pixels` (in front of
// the camera), flagging them in `inlier` when it is not null.
unsigned count_inliers(const Correspondence* c, unsigned n, const Camera& camera, const Rigid& pose,
                       double pixels, uint8_t* inlier);

}  // namespace slam
