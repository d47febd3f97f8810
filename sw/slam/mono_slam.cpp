#include "mono_slam.h"

#include <cstring>

namespace slam {

MonoSlam::MonoSlam(const Camera& camera, int width, int height, const MonoSlamParams& params)
    : camera_(camera),
      width_(width),
      height_(height),
      params_(params),
      ekf_(camera, params.filter) {
  if (params_.max_landmarks > kMaxLandmarks) params_.max_landmarks = kMaxLandmarks;
  if (params_.max_updates > kMaxObservationRows / 2) params_.max_updates = kMaxObservationRows / 2;
  ekf_.reset(params_.initial_velocity_sigma, params_.initial_angular_velocity_sigma);
}

void MonoSlam::predict(double dt) {
  ekf_.predict(dt);
}

void MonoSlam::search_windows() {
  for (int i = 0; i < ekf_.landmarks(); ++i) {
    window_[i] = SearchWindow{};
    if (!ekf_.innovation(i, &predicted_[i], &innovation_[i])) continue;  // behind the camera
    // Predicted within `border` of the edge, or beyond: leaving the view. A
    // window cut by the edge would still hold a best pixel, a wrong match.
    const Vec2& p = predicted_[i];
    if (!(p.x() >= params_.border && p.y() >= params_.border &&
          p.x() <= width_ - 1 - params_.border && p.y() <= height_ - 1 - params_.border))
      continue;
    window_[i] = search_window(predicted_[i], innovation_[i], params_.search_sigma, width_, height_,
                               params_.max_window_half);
  }
}

FrameResult MonoSlam::correct(const Correlation* results, Outcome* outcomes) {
  FrameResult out;
  const int n = ekf_.landmarks();
  Outcome outcome[kMaxLandmarks];
  // Found: under the threshold and inside the n-sigma ellipse.
  int found[kMaxLandmarks];
  double uncertainty[kMaxLandmarks];
  int found_count = 0;
  const double gate = params_.search_sigma * params_.search_sigma;
  for (int i = 0; i < n; ++i) {
    if (!window_[i].valid()) {
      outcome[i] = Outcome::kNotSearched;
      continue;
    }
    ++out.searched;
    const Correlation& r = results[i];
    if (!r.valid || r.distance > params_.max_distance) {
      outcome[i] = Outcome::kMissed;
      continue;
    }
    const Vec2 d = Vec2(r.x, r.y) - predicted_[i];
    const Mat2& S = innovation_[i];
    // d^T S^-1 d by the 2 x 2 inverse's closed form.
    const double det = S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0);
    const double m2 =
        (S(1, 1) * d.x() * d.x() - 2 * S(0, 1) * d.x() * d.y() + S(0, 0) * d.y() * d.y()) / det;
    if (!(det > 0) || !(m2 <= gate)) {
      outcome[i] = Outcome::kGated;
      continue;
    }
    outcome[i] = Outcome::kFound;
    // Insert by uncertainty, largest first; equal ones keep landmark order.
    const double u = S.trace();
    int at = found_count++;
    while (at > 0 && uncertainty[at - 1] < u) {
      found[at] = found[at - 1];
      uncertainty[at] = uncertainty[at - 1];
      --at;
    }
    found[at] = i;
    uncertainty[at] = u;
  }
  out.found = found_count;

  // The update with the most uncertain of them.
  const int used = found_count < params_.max_updates ? found_count : params_.max_updates;
  if (used > 0) {
    int landmark[kMaxObservationRows / 2];
    Vec2 measured[kMaxObservationRows / 2];
    for (int j = 0; j < used; ++j) {
      landmark[j] = found[j];
      measured[j] = Vec2(results[found[j]].x, results[found[j]].y);
    }
    // Sorted by landmark: the rows of H in state order (the result does not
    // depend on it, but one order keeps every build's rounding the same).
    for (int a = 1; a < used; ++a)
      for (int b = a; b > 0 && landmark[b - 1] > landmark[b]; --b) {
        const int l = landmark[b];
        landmark[b] = landmark[b - 1];
        landmark[b - 1] = l;
        const Vec2 m = measured[b];
        measured[b] = measured[b - 1];
        measured[b - 1] = m;
      }
    if (ekf_.update(landmark, measured, used)) {
      out.used = used;
      for (int j = 0; j < used; ++j) outcome[landmark[j]] = Outcome::kUsed;
    } else {
      out.update_refused = true;
    }
  }
  if (outcomes)
    for (int i = 0; i < n; ++i) outcomes[i] = outcome[i];

  // Deletion, from the last so the indices below stay.
  for (int i = n - 1; i >= 0; --i) {
    bool drop = outcome[i] == Outcome::kNotSearched;
    if (outcome[i] == Outcome::kMissed || outcome[i] == Outcome::kGated)
      drop = ++misses_[i] > params_.max_misses;
    else
      misses_[i] = 0;
    if (!drop) continue;
    ekf_.remove_landmark(i);
    for (int j = i; j + 1 < n - out.deleted; ++j) {
      id_[j] = id_[j + 1];
      misses_[j] = misses_[j + 1];
      std::memcpy(descriptor_[j], descriptor_[j + 1], kDescriptorBytes);
    }
    ++out.deleted;
  }
  // Well-estimated inverse-depth landmarks become points.
  for (int i = 0; i < ekf_.landmarks(); ++i)
    if (!ekf_.is_point(i) && ekf_.linearity_index(i) < params_.linearity_threshold) {
      ekf_.convert_to_point(i);
      ++out.converted;
    }
  return out;
}

int MonoSlam::add_landmarks(const Corner* corners, int count) {
  // The first landmarks the map ever has (a first frame without corners
  // leaves it to the next) are the known target's.
  const bool known_depth = next_id_ == 0;
  ++frames_;
  // Where the landmarks are now (after the update), for the separation.
  Vec2 taken[kMaxLandmarks];
  int taken_count = 0;
  for (int i = 0; i < ekf_.landmarks(); ++i) {
    Vec2 p;
    if (ekf_.observe(i, &p, nullptr)) taken[taken_count++] = p;
  }
  const double separation2 = double(params_.min_separation) * params_.min_separation;
  const double rho = 1.0 / params_.known_depth;
  // sigma_rho = sigma_d / d^2 (to first order).
  const double rho_sigma =
      known_depth ? params_.known_depth_sigma * rho * rho : params_.inverse_depth_sigma;
  int added = 0;
  // The strongest corner left each time (ties: the first in the list):
  // O(corners x landmarks), a few thousand corners at most.
  uint32_t used_mask[64] = {};  // corners already taken or rejected (the first 2048)
  const int limit = count < 2048 ? count : 2048;
  while (ekf_.landmarks() < params_.max_landmarks) {
    int best = -1;
    for (int c = 0; c < limit; ++c) {
      if (used_mask[c >> 5] & (1u << (c & 31))) continue;
      if (best >= 0 && corners[c].score <= corners[best].score) continue;
      const Corner& k = corners[c];
      bool reject = k.x < params_.border || k.y < params_.border ||
                    k.x > width_ - 1 - params_.border || k.y > height_ - 1 - params_.border;
      for (int t = 0; t < taken_count && !reject; ++t) {
        const Vec2 d = taken[t] - Vec2(k.x, k.y);
        reject = d.squaredNorm() < separation2;
      }
      if (reject) {
        used_mask[c >> 5] |= 1u << (c & 31);
        continue;
      }
      best = c;
    }
    if (best < 0) break;
    used_mask[best >> 5] |= 1u << (best & 31);
    const Corner& k = corners[best];
    if (!ekf_.add_landmark(Vec2(k.x, k.y), rho, rho_sigma)) break;
    const int i = ekf_.landmarks() - 1;
    id_[i] = next_id_++;
    misses_[i] = 0;
    std::memcpy(descriptor_[i], k.descriptor, kDescriptorBytes);
    window_[i] = SearchWindow{};  // searched from the next prediction on
    taken[taken_count++] = Vec2(k.x, k.y);
    ++added;
  }
  return added;
}

}  // namespace slam
