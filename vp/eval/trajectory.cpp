#include "trajectory.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vp {

namespace {

double rotation_angle_deg(const Eigen::Matrix3d& R) {
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

}  // namespace

TrajectoryError trajectory_error(const std::vector<TimedPose>& estimate,
                                 const std::vector<TimedPose>& truth, double rpe_delta_s,
                                 bool with_scale) {
  if (estimate.size() != truth.size())
    throw std::invalid_argument(std::to_string(estimate.size()) + " estimated poses against " +
                                std::to_string(truth.size()) + " of the truth");
  if (estimate.size() < 3)
    throw std::invalid_argument("only " + std::to_string(estimate.size()) +
                                " poses with ground truth: 3 needed for an alignment");
  const size_t n = estimate.size();
  TrajectoryError e;
  e.poses = n;
  Eigen::Matrix3Xd from(3, n), to(3, n);
  for (size_t i = 0; i < n; ++i) {
    from.col(static_cast<Eigen::Index>(i)) = estimate[i].t;
    to.col(static_cast<Eigen::Index>(i)) = truth[i].t;
  }
  const Eigen::Matrix4d T = Eigen::umeyama(from, to, with_scale);
  e.with_scale = with_scale;
  e.scale = with_scale ? T.topLeftCorner<3, 3>().col(0).norm() : 1.0;
  e.align_R = T.topLeftCorner<3, 3>() / e.scale;
  e.align_t = T.topRightCorner<3, 1>();
  double sum2 = 0, sum = 0;
  for (size_t i = 0; i < n; ++i) {
    const double d = (e.scale * (e.align_R * estimate[i].t) + e.align_t - truth[i].t).norm();
    sum2 += d * d;
    sum += d;
    e.ate_max = std::max(e.ate_max, d);
    if (i > 0) e.path_length += (truth[i].t - truth[i - 1].t).norm();
  }
  e.ate_rmse = std::sqrt(sum2 / static_cast<double>(n));
  e.ate_mean = sum / static_cast<double>(n);
  // RPE: each pose against the one closest to rpe_delta_s later (as TUM's
  // evaluate_rpe pairs them), if it is within half the shortest frame
  // interval of that instant (so a run's end makes no pairs of its own).
  double min_gap = 0;
  for (size_t i = 1; i < n; ++i) {
    const double gap = truth[i].stamp - truth[i - 1].stamp;
    if (i == 1 || gap < min_gap) min_gap = gap;
  }
  double t2 = 0, r2 = 0;
  for (size_t i = 0; i < n; ++i) {
    const double target = truth[i].stamp + rpe_delta_s;
    size_t j = i;
    for (size_t k = i + 1; k < n; ++k)
      if (std::abs(truth[k].stamp - target) < std::abs(truth[j].stamp - target)) j = k;
    if (j == i || std::abs(truth[j].stamp - target) > min_gap / 2) continue;
    // (Q_i^-1 Q_j)^-1 (P_i^-1 P_j), Q the truth, P the estimate.
    const Eigen::Matrix3d dq = truth[i].R.transpose() * truth[j].R;
    const Eigen::Vector3d tq = truth[i].R.transpose() * (truth[j].t - truth[i].t);
    const Eigen::Matrix3d dp = estimate[i].R.transpose() * estimate[j].R;
    const Eigen::Vector3d tp =
        e.scale * (estimate[i].R.transpose() * (estimate[j].t - estimate[i].t));
    const Eigen::Matrix3d err_R = dq.transpose() * dp;
    const Eigen::Vector3d err_t = dq.transpose() * (tp - tq);
    t2 += err_t.squaredNorm();
    const double a = rotation_angle_deg(err_R);
    r2 += a * a;
    ++e.rpe_pairs;
  }
  if (e.rpe_pairs) {
    e.rpe_translation_rmse = std::sqrt(t2 / static_cast<double>(e.rpe_pairs)) / rpe_delta_s;
    e.rpe_rotation_rmse_deg = std::sqrt(r2 / static_cast<double>(e.rpe_pairs)) / rpe_delta_s;
  }
  return e;
}

nlohmann::json to_json(const TrajectoryError& e) {
  nlohmann::json j;
  j["poses"] = e.poses;
  j["alignment"] = {{"method", e.with_scale ? "Sim(3) least squares (Umeyama, with scale)"
                                            : "SE(3) least squares (Umeyama, no scale)"},
                    {"scale", e.scale},
                    {"rotation",
                     {{e.align_R(0, 0), e.align_R(0, 1), e.align_R(0, 2)},
                      {e.align_R(1, 0), e.align_R(1, 1), e.align_R(1, 2)},
                      {e.align_R(2, 0), e.align_R(2, 1), e.align_R(2, 2)}}},
                    {"translation", {e.align_t.x(), e.align_t.y(), e.align_t.z()}}};
  j["ate_m"] = {{"rmse", e.ate_rmse}, {"mean", e.ate_mean}, {"max", e.ate_max}};
  if (e.rpe_pairs) {
    j["rpe_per_s"] = {{"pairs", e.rpe_pairs},
                      {"translation_rmse_m", e.rpe_translation_rmse},
                      {"rotation_rmse_deg", e.rpe_rotation_rmse_deg}};
  } else {
    j["rpe_per_s"] = nullptr;  // the run is shorter than a second
  }
  j["path_length_m"] = e.path_length;
  j["ate_rmse_percent_of_path"] =
      e.path_length > 0 ? nlohmann::json(100.0 * e.ate_rmse / e.path_length) : nullptr;
  return j;
}

}  // namespace vp
