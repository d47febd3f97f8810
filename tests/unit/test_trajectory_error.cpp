// vp/eval/trajectory: the alignment takes out any rigid motion between the
// estimate's frame and the truth's; ATE and RPE then measure what is left.
#include <gtest/gtest.h>

#include <cmath>

#include "vp/eval/trajectory.h"

namespace {

std::vector<vp::TimedPose> circle(int n, double fps) {
  std::vector<vp::TimedPose> out;
  for (int i = 0; i < n; ++i) {
    const double t = i / fps, a = 0.5 * t;
    out.push_back({t, Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                   Eigen::Vector3d(std::cos(a), std::sin(a), 1.5)});
  }
  return out;
}

TEST(TrajectoryError, ARigidlyMovedCopyOfTheTruthHasNoError) {
  const auto truth = circle(60, 30);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -2, 5);
  std::vector<vp::TimedPose> estimate = truth;
  for (auto& p : estimate) {
    p.R = R * p.R;
    p.t = R * p.t + t;
  }
  const vp::TrajectoryError e = vp::trajectory_error(estimate, truth);
  EXPECT_LT(e.ate_rmse, 1e-12);
  EXPECT_LT(e.ate_max, 1e-12);
  EXPECT_LT((e.align_R - R.transpose()).norm(), 1e-12);
  EXPECT_LT(e.rpe_translation_rmse, 1e-12);
  EXPECT_LT(e.rpe_rotation_rmse_deg, 1e-5);  // acos near 1: the angle to sqrt(eps)
  // 60 frames at 30 fps: pairs (i, i + 30) for i = 0..29.
  EXPECT_EQ(e.rpe_pairs, 30u);
  // The path: 59 chords of 0.5 / 30 rad on the unit circle.
  EXPECT_NEAR(e.path_length, 59 * 2 * std::sin(0.25 / 30), 1e-12);
}

TEST(TrajectoryError, AConstantDriftShowsInTheRelativeError) {
  // The estimate runs 2 % fast along the path: 1 s covers 0.5 rad of
  // arc, 2 % of the chord is the RPE's translation.
  const auto truth = circle(61, 30);
  std::vector<vp::TimedPose> estimate = circle(61, 30 / 1.02);
  for (size_t i = 0; i < estimate.size(); ++i) estimate[i].stamp = truth[i].stamp;
  const vp::TrajectoryError e = vp::trajectory_error(estimate, truth);
  const double chord = 2 * std::sin(0.25), fast_chord = 2 * std::sin(0.25 * 1.02);
  EXPECT_EQ(e.rpe_pairs, 31u);
  EXPECT_NEAR(e.rpe_translation_rmse, fast_chord - chord, 2e-3);
  EXPECT_NEAR(e.rpe_rotation_rmse_deg, 0.01 * 180 / M_PI, 1e-6);
  EXPECT_GT(e.ate_rmse, 0.0);
}

TEST(TrajectoryError, AScaledCopyNeedsTheSim3Alignment) {
  // A monocular estimate at half the scale, rigidly moved: SE(3) leaves an
  // error, Sim(3) takes it out and reports the scale that does.
  const auto truth = circle(60, 30);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<vp::TimedPose> estimate = truth;
  for (auto& p : estimate) {
    p.R = R * p.R;
    p.t = 0.5 * (R * p.t) + Eigen::Vector3d(1, 2, 3);
  }
  EXPECT_GT(vp::trajectory_error(estimate, truth).ate_rmse, 0.1);
  const vp::TrajectoryError e = vp::trajectory_error(estimate, truth, 1.0, true);
  EXPECT_NEAR(e.scale, 2.0, 1e-12);
  EXPECT_LT(e.ate_rmse, 1e-12);
  EXPECT_LT(e.rpe_translation_rmse, 1e-12);
  EXPECT_EQ(vp::to_json(e)["alignment"]["scale"].get<double>(), e.scale);
}

TEST(TrajectoryError, TooFewOrUnpairedPosesAreRefused) {
  const auto truth = circle(5, 30);
  EXPECT_THROW(
      vp::trajectory_error({truth.begin(), truth.begin() + 2}, {truth.begin(), truth.begin() + 2}),
      std::invalid_argument);
  EXPECT_THROW(vp::trajectory_error(truth, {truth.begin(), truth.begin() + 4}),
               std::invalid_argument);
}

}  // namespace
