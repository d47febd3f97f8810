#include "tracker.h"

namespace slam {

void Tracker::make_keyframe(const Pixel* keypoints, unsigned count, const DepthImage& depth,
                            const Rigid& world_from_camera) {
  keyframe_set_ = true;
  keyframe_count_ = count;
  keyframe_valid_ = 0;
  for (unsigned i = 0; i < count; ++i) {
    const double z = depth.at(keypoints[i]);
    keyframe_has_depth_[i] = z > 0;
    keyframe_pixels_[i] = keypoints[i];
    keyframe_points_[i] = camera_.back_project(keypoints[i].x, keypoints[i].y, z);
    keyframe_valid_ += z > 0;
  }
  world_from_keyframe_ = world_from_camera;
  last_flow_ = 0;
}

bool Tracker::track(const Pixel* keypoints, unsigned count, const DepthImage& depth,
                    const uint16_t* match_of_keyframe_point, uint32_t frame, TrackResult* result) {
  if (count > kCapacity) return false;
  if (keyframe_set_) {
    for (unsigned q = 0; q < keyframe_count_; ++q)
      if (match_of_keyframe_point[q] != kNoMatch && match_of_keyframe_point[q] >= count)
        return false;
  }
  TrackResult r;
  if (!keyframe_set_ || keyframe_valid_ == 0) {
    // The first frame, or a keyframe without depth: start (again) here.
    r.lost = keyframe_set_;
    r.world_from_camera = world_from_camera_;
    make_keyframe(keypoints, count, depth, world_from_camera_);
    r.keyframe = true;
    *result = r;
    return true;
  }
  unsigned n = 0;
  for (unsigned q = 0; q < keyframe_count_; ++q) {
    const uint16_t m = match_of_keyframe_point[q];
    if (m == kNoMatch || !keyframe_has_depth_[q]) continue;
    query_of_[n] = static_cast<uint16_t>(q);
    Correspondence& c = correspondences_[n++];
    c.reference = keyframe_points_[q];
    c.pixel = Vec2(keypoints[m].x, keypoints[m].y);
    const double z = depth.at(keypoints[m]);
    c.has_current = z > 0;
    c.current = camera_.back_project(keypoints[m].x, keypoints[m].y, z);
  }
  r.correspondences = n;
  // A seed per frame: the same frame draws the same samples on every run.
  const uint32_t seed = (frame + 1u) * 2654435761u;
  const PoseEstimate e =
      estimate_pose(correspondences_, n, camera_, params_.pose, seed, inlier_, scratch_);
  r.inliers = e.inliers;
  if (!e.ok) {
    r.lost = true;
    r.world_from_camera = world_from_camera_;
    // A frame that could anchor the tracking becomes the keyframe (at the
    // held pose); one without (no depth, no keypoints) leaves the keyframe
    // as it is, for the next frame to try again.
    unsigned with_depth = 0;
    for (unsigned i = 0; i < count; ++i) with_depth += depth.at(keypoints[i]) > 0;
    if (with_depth >= params_.pose.min_inliers) {
      make_keyframe(keypoints, count, depth, world_from_camera_);
      r.keyframe = true;
    }
    *result = r;
    return true;
  }
  world_from_camera_ = world_from_keyframe_.after(e.current_from_reference.inverse());
  r.world_from_camera = world_from_camera_;
  const Rigid& motion = e.current_from_reference;
  const bool moved =
      motion.t.squaredNorm() > params_.keyframe_translation * params_.keyframe_translation ||
      rotation_cosine(motion.R) < params_.keyframe_rotation_cos;
  const bool thin = static_cast<double>(e.inliers) <
                    params_.keyframe_inlier_ratio * static_cast<double>(keyframe_valid_);
  double flow = 0;
  for (unsigned i = 0; i < n; ++i) {
    if (!inlier_[i]) continue;
    const Pixel& k = keyframe_pixels_[query_of_[i]];
    flow += (correspondences_[i].pixel - Vec2(k.x, k.y)).norm();
  }
  flow /= e.inliers;
  r.flow_pixels = flow;
  const double step = flow > last_flow_ ? flow - last_flow_ : 0.0;
  const bool out_of_reach = params_.max_flow_pixels > 0 && flow + step > params_.max_flow_pixels;
  last_flow_ = flow;
  if (moved || thin || out_of_reach) {
    make_keyframe(keypoints, count, depth, world_from_camera_);
    r.keyframe = true;
  }
  *result = r;
  return true;
}

}  // namespace slam
