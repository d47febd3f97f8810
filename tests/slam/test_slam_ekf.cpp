// The EKF-SLAM filter (sw/slam/ekf.h) on the host: its Jacobians against
// numeric derivatives of its own models, the landmark parametrisation, and
// a run on exact observations of a known world that stays symmetric
// positive definite and follows the camera.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sw/slam/ekf.h"
#include "tests/support/covariance.h"

namespace {

using slam::Vec2;
using slam::Vec3;

const slam::Camera kCamera{525.0, 525.0, 319.5, 239.5};

slam::StateVector camera_state(const Vec3& r, const slam::Quat& q, const Vec3& v, const Vec3& w) {
  slam::StateVector x(slam::kCameraStates);
  x << r, q.normalized(), v, w;
  return x;
}

// Landmark i's observation Jacobian against the central difference of its
// predicted pixel by each state.
void expect_observation_jacobian_is_numeric(const slam::Ekf& f, int i) {
  const slam::StateVector x = f.state();
  Vec2 pixel;
  slam::ObservationJacobian H;
  ASSERT_TRUE(f.observe(i, &pixel, &H));
  const double h = 1e-7;
  for (int j = 0; j < f.states(); ++j) {
    slam::StateVector a = x, b = x;
    a(j) += h;
    b(j) -= h;
    slam::Ekf fa = f, fb = f;
    fa.set_state(a);
    fb.set_state(b);
    Vec2 pa, pb;
    ASSERT_TRUE(fa.observe(i, &pa, nullptr) && fb.observe(i, &pb, nullptr));
    const Vec2 numeric = (pa - pb) / (2 * h);
    EXPECT_LT((H.col(j) - numeric).norm(), 1e-4 * (1 + numeric.norm())) << i << " " << j;
  }
}

TEST(SlamEkf, ThePredictionsJacobianIsTheModelsDerivative) {
  slam::EkfParams noiseless;
  noiseless.linear_acceleration_sigma = 0;
  noiseless.angular_acceleration_sigma = 0;
  const slam::StateVector x0 = camera_state(Vec3(0.1, -0.2, 0.3), slam::Quat(0.9, 0.1, -0.2, 0.3),
                                            Vec3(0.5, 0.1, -0.2), Vec3(0.3, -0.6, 0.2));
  const double dt = 1.0 / 30;
  auto predicted = [&](const slam::StateVector& x) {
    slam::Ekf f(kCamera, noiseless);
    f.set_state(x);
    f.predict(dt);
    return slam::StateVector(f.state());
  };
  // P1 = F P0 F^T with P0 = I: compare with the numeric F.
  slam::Ekf f(kCamera, noiseless);
  f.set_state(x0);
  f.set_covariance(Eigen::Matrix<double, 13, 13>::Identity());
  f.predict(dt);
  Eigen::Matrix<double, 13, 13> F;
  const double h = 1e-7;
  for (int j = 0; j < 13; ++j) {
    slam::StateVector a = x0, b = x0;
    a(j) += h;
    b(j) -= h;
    F.col(j) = (predicted(a) - predicted(b)) / (2 * h);
  }
  const Eigen::Matrix<double, 13, 13> want = F * F.transpose();
  EXPECT_LT((f.covariance() - want).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(SlamEkf, TheObservationsJacobianIsTheModelsDerivative) {
  slam::Ekf f(kCamera, {});
  f.set_state(camera_state(Vec3(0, 0, 0), slam::Quat(1, 0, 0, 0), Vec3::Zero(), Vec3::Zero()));
  ASSERT_TRUE(f.add_landmark(Vec2(400, 300)));
  ASSERT_TRUE(f.add_landmark(Vec2(100, 80)));
  // Move the camera and the landmarks' estimates somewhere general.
  slam::StateVector x = f.state();
  x.segment<3>(0) = Vec3(0.2, -0.1, 0.3);
  x.segment<4>(3) = slam::Quat(0.98, 0.05, -0.1, 0.02).normalized();
  x(13 + 5) = 0.4;
  x(19 + 5) = 0.7;
  f.set_state(x);
  for (int i = 0; i < 2; ++i) expect_observation_jacobian_is_numeric(f, i);
}

TEST(SlamEkf, ANewLandmarkLiesOnItsPixelsRayAtTheInitialDepth) {
  slam::EkfParams params;
  slam::Ekf f(kCamera, params);
  f.set_state(
      camera_state(Vec3(1, 2, 0.5), slam::Quat(0.95, 0.1, 0.2, -0.1), Vec3::Zero(), Vec3::Zero()));
  ASSERT_TRUE(f.add_landmark(Vec2(200, 350)));
  Vec2 pixel;
  ASSERT_TRUE(f.observe(0, &pixel, nullptr));
  EXPECT_LT((pixel - Vec2(200, 350)).norm(), 1e-9);
  const slam::Rigid pose = f.pose();
  const Vec3 in_camera = pose.inverse().apply(f.landmark_point(0));
  EXPECT_NEAR(in_camera.z(), 1.0 / params.initial_inverse_depth, 1e-9);
  for (int i = 1; i < slam::kMaxLandmarks; ++i) ASSERT_TRUE(f.add_landmark(Vec2(10 * i, 20)));
  EXPECT_FALSE(f.add_landmark(Vec2(1, 1)));  // the map is full
  f.remove_landmark(0);
  EXPECT_EQ(f.landmarks(), slam::kMaxLandmarks - 1);
  ASSERT_TRUE(f.observe(0, &pixel, nullptr));
  EXPECT_LT((pixel - Vec2(10, 20)).norm(), 1e-9);  // the next one moved down
}

// A filter some way into a run: a few landmarks with their correlations.
slam::Ekf a_filter_with_landmarks() {
  slam::Ekf f(kCamera, {});
  f.reset(0.2, 0.2);
  slam::StateVector x = f.state();
  x.segment<3>(7) = Vec3(0.3, 0.0, 0.1);  // moving: the landmarks' depths show in the image
  f.set_state(x);
  const Vec2 pixels[] = {Vec2(400, 300), Vec2(100, 80), Vec2(320, 240), Vec2(550, 400)};
  for (const Vec2& p : pixels) EXPECT_TRUE(f.add_landmark(p));
  f.predict(1.0 / 30);
  const int which[] = {0, 2};
  const Vec2 measured[] = {Vec2(401, 299), Vec2(321, 241)};
  EXPECT_TRUE(f.update(which, measured, 2));
  f.predict(1.0 / 30);
  return f;
}

// S from the compact blocks equals H P H^T + R with the whole H.
TEST(SlamEkf, TheInnovationCovarianceIsHPHtPlusR) {
  const slam::Ekf f = a_filter_with_landmarks();
  for (int i = 0; i < f.landmarks(); ++i) {
    Vec2 pixel, again;
    slam::Mat2 S;
    slam::ObservationJacobian H;
    ASSERT_TRUE(f.innovation(i, &pixel, &S));
    ASSERT_TRUE(f.observe(i, &again, &H));
    EXPECT_EQ(pixel, again);
    const slam::Mat2 want =
        H * f.covariance() * H.transpose() + slam::Mat2::Identity() * slam::EkfParams{}.pixel_sigma;
    EXPECT_LT((S - want).cwiseAbs().maxCoeff(), 1e-12 * want.norm()) << i;
    EXPECT_GT(S.determinant(), 0.0);
  }
}

// Converted to a point, a landmark stays where it was, its covariance is
// J P J^T with J the numeric derivative of its point by its six states, the
// others' states and the camera's are untouched, and it projects the same.
TEST(SlamEkf, AConvertedLandmarkKeepsItsPointAndCarriesItsCovariance) {
  slam::Ekf f = a_filter_with_landmarks();
  // An observed landmark: its inverse depth is correlated with the rest (an
  // unobserved one's is not, and the sign of dX/drho would not show).
  const int i = 0, k = f.landmark_offset(i);
  const double rho_camera = f.covariance().block<1, 13>(k + 5, 0).norm();
  ASSERT_GT(rho_camera, 0.0);
  const Vec3 point = f.landmark_point(i);
  Vec2 before;
  ASSERT_TRUE(f.observe(i, &before, nullptr));
  Eigen::Matrix<double, 3, 6> J;
  const double h = 1e-7;
  for (int j = 0; j < 6; ++j) {
    slam::Ekf a = f, b = f;
    slam::StateVector xa = f.state(), xb = f.state();
    xa(k + j) += h;
    xb(k + j) -= h;
    a.set_state(xa);
    b.set_state(xb);
    J.col(j) = (a.landmark_point(i) - b.landmark_point(i)) / (2 * h);
  }
  const Eigen::Matrix3d want = J * f.covariance().block<6, 6>(k, k) * J.transpose();
  const Eigen::Matrix<double, 3, 13> cross_want = J * f.covariance().block<6, 13>(k, 0);
  const slam::StateVector x_before = f.state();
  const int states = f.states();
  f.convert_to_point(i);
  EXPECT_TRUE(f.is_point(i));
  EXPECT_EQ(f.states(), states - 3);
  EXPECT_EQ(f.landmark_offset(i + 1), k + 3);
  EXPECT_LT((f.landmark_point(i) - point).norm(), 1e-12);
  EXPECT_LT((f.covariance().block<3, 3>(k, k) - want).cwiseAbs().maxCoeff(), 1e-6 * want.norm());
  EXPECT_LT((f.covariance().block<3, 13>(k, 0) - cross_want).cwiseAbs().maxCoeff(),
            1e-6 * (1 + cross_want.norm()));
  EXPECT_EQ(f.state().head(k), x_before.head(k));
  EXPECT_EQ(f.state().tail(states - k - 6), x_before.tail(states - k - 6));
  Vec2 after;
  ASSERT_TRUE(f.observe(i, &after, nullptr));
  EXPECT_LT((after - before).norm(), 1e-9);
  EXPECT_EQ(f.linearity_index(i), 0.0);
}

// The observation Jacobian of a point landmark is its model's derivative too.
TEST(SlamEkf, APointsObservationJacobianIsTheModelsDerivative) {
  slam::Ekf f = a_filter_with_landmarks();
  f.convert_to_point(2);
  expect_observation_jacobian_is_numeric(f, 2);
}

// The camera translates sideways and turns slowly past a field of points;
// each frame the filter observes up to six landmarks (exact projections
// with seeded half-pixel noise), starting new ones as they are needed. The
// first frame's landmarks come at their true depth (the scale), the
// initial velocity is known, the rest is estimated.
TEST(SlamEkf, ARunOnAKnownWorldFollowsTheCameraAndStaysPositiveDefinite) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-3, 3), uy(-1.5, 1.5), uz(3, 6), noise(-0.5, 0.5);
  std::vector<Vec3> world;
  for (int i = 0; i < 200; ++i) world.push_back(Vec3(ux(rng), uy(rng), uz(rng)));
  const Vec3 velocity(0.3, 0, 0.05);
  const Vec3 angular(0, 0.1, 0);
  auto truth = [&](double t) {
    slam::Rigid p;
    p.R = Eigen::AngleAxisd(0.1 * t, Vec3::UnitY()).toRotationMatrix();
    p.t = velocity * t;
    return p;
  };
  slam::Ekf f(kCamera, {});
  f.reset(0.01, 0.01);
  slam::StateVector x = f.state();
  x.segment<3>(7) = velocity;
  x.segment<3>(10) = angular;
  f.set_state(x);
  std::vector<int> ids;  // the world point of each landmark
  const double dt = 1.0 / 30;
  double worst = 0;
  for (int frame = 0; frame < 90; ++frame) {
    const slam::Rigid pose = truth(frame * dt);
    if (frame) f.predict(dt);
    auto project = [&](int id, Vec2* px) {
      const Vec3 c = pose.inverse().apply(world[static_cast<size_t>(id)]);
      if (c.z() < 0.5) return false;
      *px = kCamera.project(c);
      return px->x() >= 0 && px->y() >= 0 && px->x() < 640 && px->y() < 480;
    };
    // Observe the visible landmarks (at most six), drop the invisible.
    std::vector<int> which;
    std::vector<Vec2> measured;
    for (int i = f.landmarks() - 1; i >= 0; --i) {
      Vec2 px;
      if (!project(ids[static_cast<size_t>(i)], &px)) {
        f.remove_landmark(i);
        ids.erase(ids.begin() + i);
      }
    }
    // Six a frame, taken in turn, so every landmark is observed often.
    for (int j = 0; j < f.landmarks() && which.size() < 6; ++j) {
      const int i = (frame * 6 + j) % f.landmarks();
      Vec2 px = Vec2::Zero();
      ASSERT_TRUE(project(ids[static_cast<size_t>(i)], &px));  // the invisible are gone
      which.push_back(i);
      measured.push_back(px + Vec2(noise(rng), noise(rng)));
    }
    if (!which.empty()) {
      ASSERT_TRUE(f.update(which.data(), measured.data(), static_cast<int>(which.size())));
    }
    // Keep the map at ten landmarks from unused visible points.
    for (int id = 0; id < 200 && f.landmarks() < 10; ++id) {
      Vec2 px;
      if (std::find(ids.begin(), ids.end(), id) != ids.end() || !project(id, &px)) continue;
      // The first frame's landmarks at their true depth (the known target
      // that fixes the scale); later ones from the prior.
      const double depth = pose.inverse().apply(world[static_cast<size_t>(id)]).z();
      ASSERT_TRUE(frame == 0 ? f.add_landmark(px, 1.0 / depth, 1e-3) : f.add_landmark(px));
      ids.push_back(id);
    }
    // Symmetric, positive definite.
    const slam::ConstCovarianceMap P = f.covariance();
    EXPECT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0) << frame;
    EXPECT_EQ(test::covariance_problem(P), "") << frame;
    EXPECT_GE(P.diagonal().minCoeff(), 0.0) << frame;
    EXPECT_TRUE(f.state().allFinite()) << frame;
    worst = std::max(worst, (f.position() - pose.t).norm());
  }
  // 3 s, 0.9 m travelled: the camera followed within 2 cm (2 % of the
  // path, the accuracy the whole SLAM loop is held to on the ISS).
  EXPECT_LT(worst, 0.02);
}

}  // namespace
