#include "pose.h"

namespace slam {

namespace {

struct XorShift32 {
  uint32_t state;
  uint32_t next() {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
  }
  // Uniform in [0, n) for n small against 2^32 (the bias is below 1e-6).
  unsigned below(unsigned n) { return next() % n; }
};

// x^k by squaring: the same IEEE operations everywhere (no libm pow or log).
double power(double x, unsigned k) {
  double result = 1.0;
  for (; k; k >>= 1, x *= x)
    if (k & 1) result *= x;
  return result;
}

}  // namespace

unsigned count_inliers(const Correspondence* c, unsigned n, const Camera& camera, const Rigid& pose,
                       double pixels, uint8_t* inlier) {
  const double limit = pixels * pixels;
  unsigned count = 0;
  for (unsigned i = 0; i < n; ++i) {
    const Vec3 p = pose.apply(c[i].reference);
    const bool ok = p.z() > 0 && (camera.project(p) - c[i].pixel).squaredNorm() <= limit;
    if (inlier) inlier[i] = ok;
    count += ok;
  }
  return count;
}

Rigid refine_pose(const Correspondence* c, unsigned n, const uint8_t* use, const Camera& camera,
                  Rigid pose, unsigned iterations) {
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  for (unsigned it = 0; it < iterations; ++it) {
    Mat6 H = Mat6::Zero();
    Vec6 g = Vec6::Zero();
    unsigned used = 0;
    for (unsigned i = 0; i < n; ++i) {
      if (!use[i]) continue;
      const Vec3 p = pose.apply(c[i].reference);
      if (!(p.z() > 0)) continue;
      const double iz = 1.0 / p.z();
      const Vec2 r = camera.project(p) - c[i].pixel;
      // d(pixel)/d(p), then d(p)/d(translation, rotation) for the left
      // update p -> R(w) p + dt: [I | -[p]x].
      Eigen::Matrix<double, 2, 3> dpi;
      dpi << camera.fx * iz, 0, -camera.fx * p.x() * iz * iz, 0, camera.fy * iz,
          -camera.fy * p.y() * iz * iz;
      Eigen::Matrix<double, 2, 6> J;
      J.leftCols<3>() = dpi;
      J.rightCols<3>() = -dpi * skew(p);
      H += J.transpose() * J;
      g += J.transpose() * r;
      if (c[i].has_current) {
        // The measured depth, in pixel units at the point's distance
        // (fx / z pixels per metre): it tells a turn from a sideways move,
        // which the reprojection of a distant, flat scene barely does.
        const double w = camera.fx * iz;
        const double rz = w * (p.z() - c[i].current.z());
        Eigen::Matrix<double, 1, 6> Jz;
        Jz << 0, 0, w, w * p.y(), -w * p.x(), 0;  // row z of [I | -[p]x]
        H += Jz.transpose() * Jz;
        g += Jz.transpose() * rz;
      }
      ++used;
    }
    if (used < 3) break;
    const Vec6 step = H.ldlt().solve(-g);
    if (!step.allFinite()) break;
    // The rotation vector w is applied as the Cayley rotation of w / 2.
    const Mat3 dR = cayley(step.tail<3>() / 2.0);
    pose.R = dR * pose.R;
    pose.t = dR * pose.t + step.head<3>();
  }
  return pose;
}

PoseEstimate estimate_pose(const Correspondence* c, unsigned n, const Camera& camera,
                           const PoseParams& params, uint32_t seed, uint8_t* inlier,
                           uint16_t* scratch) {
  PoseEstimate best;
  // The sampler draws among the correspondences with depth in both frames.
  for (unsigned i = 0; i < n; ++i) {
    inlier[i] = 0;
    if (c[i].has_current) scratch[best.candidates++] = static_cast<uint16_t>(i);
  }
  if (best.candidates < 3 || n < params.min_inliers) return best;
  auto nth_candidate = [&](unsigned k) { return scratch[k]; };
  XorShift32 random{seed ? seed : 0x9E3779B9u};
  const double spread2 = params.min_spread * params.min_spread;
  Rigid best_pose;
  unsigned best_count = 0;
  for (unsigned h = 0; h < params.hypotheses; ++h) {
    if (best_count > 0) {
      const double w = static_cast<double>(best_count) / n;
      if (power(1.0 - w * w * w, h) <= 1.0 - params.confidence) break;
    }
    ++best.hypotheses;
    unsigned pick[3];
    pick[0] = nth_candidate(random.below(best.candidates));
    pick[1] = nth_candidate(random.below(best.candidates));
    pick[2] = nth_candidate(random.below(best.candidates));
    const Vec3 a[3] = {c[pick[0]].reference, c[pick[1]].reference, c[pick[2]].reference};
    const Vec3 b[3] = {c[pick[0]].current, c[pick[1]].current, c[pick[2]].current};
    if ((a[0] - a[1]).squaredNorm() < spread2 || (a[0] - a[2]).squaredNorm() < spread2 ||
        (a[1] - a[2]).squaredNorm() < spread2)
      continue;  // repeated or crowded: a poorly conditioned sample
    Rigid hypothesis;
    if (!align_rigid(a, b, 3, &hypothesis)) continue;
    const unsigned count = count_inliers(c, n, camera, hypothesis, params.inlier_pixels, nullptr);
    if (count > best_count) {
      best_count = count;
      best_pose = hypothesis;
    }
  }
  if (best_count < params.min_inliers) return best;
  Rigid pose = best_pose;
  for (unsigned round = 0; round < params.rounds; ++round) {
    count_inliers(c, n, camera, pose, params.inlier_pixels, inlier);
    pose = refine_pose(c, n, inlier, camera, pose, params.iterations);
  }
  best.inliers = count_inliers(c, n, camera, pose, params.inlier_pixels, inlier);
  // A pose most matches disagree with is a wrong one that found a few
  // accidental supporters, not a measurement.
  const bool agreed = static_cast<double>(best.inliers) >= params.min_inlier_ratio * n;
  if (best.inliers < params.min_inliers || !agreed || !pose.R.allFinite() || !pose.t.allFinite()) {
    for (unsigned i = 0; i < n; ++i) inlier[i] = 0;
    best.inliers = 0;
    return best;
  }
  best.ok = true;
  best.current_from_reference = pose;
  return best;
}

}  // namespace slam
