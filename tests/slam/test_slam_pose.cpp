// The SLAM firmware's pose code (sw/slam), built for the host: Cayley
// rotations, Umeyama alignment, RANSAC + Gauss-Newton pose and the tracker's
// keyframe and tracking-lost rules, against poses chosen by the test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "sw/slam/geometry.h"
#include "sw/slam/pose.h"
#include "sw/slam/tracker.h"

namespace {

using slam::Mat3;
using slam::Rigid;
using slam::Vec2;
using slam::Vec3;

const slam::Camera kCamera{525.0, 525.0, 319.5, 239.5};

Mat3 axis_angle(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Rigid motion(const Vec3& axis, double angle, const Vec3& t) {
  Rigid m;
  m.R = axis_angle(axis, angle);
  m.t = t;
  return m;
}

double rotation_error(const Mat3& a, const Mat3& b) {
  return (a - b).norm();
}

// Points in front of the reference camera, 1 to 4 m away, inside the image.
std::vector<Vec3> scene_points(unsigned n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 639), v(0, 479), z(1.0, 4.0);
  std::vector<Vec3> out;
  for (unsigned i = 0; i < n; ++i) out.push_back(kCamera.back_project(u(rng), v(rng), z(rng)));
  return out;
}

std::vector<slam::Correspondence> exact_correspondences(const std::vector<Vec3>& points,
                                                        const Rigid& current_from_reference) {
  std::vector<slam::Correspondence> c;
  for (const Vec3& p : points) {
    const Vec3 q = current_from_reference.apply(p);
    c.push_back({p, kCamera.project(q), q, true});
  }
  return c;
}

TEST(SlamGeometry, CayleyIsTheRotationByTwiceTheArctangent) {
  // c = tan(theta / 2) about z: the rotation by theta about z.
  for (double theta : {0.0, 0.01, 0.3, 1.5, 3.0}) {
    const Mat3 r = slam::cayley(Vec3(0, 0, std::tan(theta / 2)));
    EXPECT_LT(rotation_error(r, axis_angle(Vec3::UnitZ(), theta)), 1e-14) << theta;
  }
  const Mat3 r = slam::cayley(Vec3(0.3, -0.2, 0.7));
  EXPECT_LT((r * r.transpose() - Mat3::Identity()).norm(), 1e-15);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
}

TEST(SlamGeometry, UmeyamaRecoversAKnownMotion) {
  std::mt19937 rng(1);
  const std::vector<Vec3> from = scene_points(10, rng);
  const Rigid truth = motion(Vec3(1, 2, 3), 0.4, Vec3(0.3, -0.1, 0.2));
  std::vector<Vec3> to;
  for (const Vec3& p : from) to.push_back(truth.apply(p));
  Rigid got;
  ASSERT_TRUE(slam::align_rigid(from.data(), to.data(), 10, &got));
  EXPECT_LT(rotation_error(got.R, truth.R), 1e-12);
  EXPECT_LT((got.t - truth.t).norm(), 1e-12);
  EXPECT_NEAR(got.R.determinant(), 1.0, 1e-12);
  // Three points (the minimal sample) determine it too.
  ASSERT_TRUE(slam::align_rigid(from.data(), to.data(), 3, &got));
  EXPECT_LT(rotation_error(got.R, truth.R), 1e-12);
}

TEST(SlamGeometry, UmeyamaRefusesPointsOnALine) {
  const Vec3 line[3] = {Vec3(0, 0, 1), Vec3(0.1, 0, 1), Vec3(0.3, 0, 1)};
  Rigid got;
  EXPECT_FALSE(slam::align_rigid(line, line, 3, &got));
  EXPECT_FALSE(slam::align_rigid(line, line, 2, &got));
}

TEST(SlamPose, ExactCorrespondencesGiveTheMotionToRounding) {
  std::mt19937 rng(2);
  const Rigid truth = motion(Vec3(0.2, 1, 0.1), 0.08, Vec3(0.05, -0.02, 0.03));
  const auto c = exact_correspondences(scene_points(300, rng), truth);
  std::vector<uint8_t> inlier(c.size());
  std::vector<uint16_t> scratch(c.size());
  const slam::PoseEstimate e =
      slam::estimate_pose(c.data(), static_cast<unsigned>(c.size()), kCamera, slam::PoseParams{}, 7,
                          inlier.data(), scratch.data());
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.inliers, 300u);
  EXPECT_EQ(e.candidates, 300u);
  EXPECT_LT(rotation_error(e.current_from_reference.R, truth.R), 1e-10);
  EXPECT_LT((e.current_from_reference.t - truth.t).norm(), 1e-10);
}

TEST(SlamPose, OutliersAreRejectedAndTheInliersGiveTheMotion) {
  std::mt19937 rng(3);
  const Rigid truth = motion(Vec3(-0.3, 1, 0.2), -0.1, Vec3(-0.04, 0.01, 0.06));
  auto c = exact_correspondences(scene_points(400, rng), truth);
  // Every third a wrong match: a pixel and a depth elsewhere, 40 px or more off.
  std::uniform_real_distribution<double> offset(40, 200);
  std::vector<bool> outlier(c.size());
  for (size_t i = 0; i < c.size(); i += 3) {
    outlier[i] = true;
    c[i].pixel += Vec2(offset(rng), -offset(rng));
    c[i].current = kCamera.back_project(c[i].pixel.x(), c[i].pixel.y(), 2.5);
  }
  std::vector<uint8_t> inlier(c.size());
  std::vector<uint16_t> scratch(c.size());
  const slam::PoseEstimate e =
      slam::estimate_pose(c.data(), static_cast<unsigned>(c.size()), kCamera, slam::PoseParams{},
                          11, inlier.data(), scratch.data());
  ASSERT_TRUE(e.ok);
  for (size_t i = 0; i < c.size(); ++i) EXPECT_EQ(inlier[i] != 0, !outlier[i]) << i;
  EXPECT_LT(rotation_error(e.current_from_reference.R, truth.R), 1e-10);
  EXPECT_LT((e.current_from_reference.t - truth.t).norm(), 1e-10);
}

TEST(SlamPose, QuantisedPixelsAndDepthGiveTheMotionToAMillimetre) {
  // What the platform measures: integer keypoints, depth in 1/5000 m steps.
  std::mt19937 rng(4);
  const Rigid truth = motion(Vec3(0, 1, 0), 0.05, Vec3(0.03, 0, 0.02));
  std::vector<slam::Correspondence> c;
  for (const Vec3& p : scene_points(300, rng)) {
    const Vec2 ref_px = kCamera.project(p).array().round();
    const Vec3 ref = kCamera.back_project(ref_px.x(), ref_px.y(), std::round(p.z() * 5000) / 5000);
    const Vec3 q = truth.apply(p);
    const Vec2 px = kCamera.project(q).array().round();
    c.push_back(
        {ref, px, kCamera.back_project(px.x(), px.y(), std::round(q.z() * 5000) / 5000), true});
  }
  std::vector<uint8_t> inlier(c.size());
  std::vector<uint16_t> scratch(c.size());
  const slam::PoseEstimate e =
      slam::estimate_pose(c.data(), static_cast<unsigned>(c.size()), kCamera, slam::PoseParams{}, 5,
                          inlier.data(), scratch.data());
  ASSERT_TRUE(e.ok);
  EXPECT_GT(e.inliers, 290u);
  EXPECT_LT((e.current_from_reference.t - truth.t).norm(), 1e-3);
  EXPECT_LT(rotation_error(e.current_from_reference.R, truth.R), 1e-3);
}

TEST(SlamPose, GaussNewtonConvergesFromAPerturbedStart) {
  std::mt19937 rng(5);
  const Rigid truth = motion(Vec3(1, 0, 1), 0.1, Vec3(0.1, 0.02, -0.05));
  const auto c = exact_correspondences(scene_points(100, rng), truth);
  std::vector<uint8_t> use(c.size(), 1);
  Rigid start = truth;
  start.R = axis_angle(Vec3(0, 1, 0), 0.03) * start.R;
  start.t += Vec3(0.02, -0.01, 0.03);
  const Rigid got =
      slam::refine_pose(c.data(), static_cast<unsigned>(c.size()), use.data(), kCamera, start, 8);
  EXPECT_LT(rotation_error(got.R, truth.R), 1e-12);
  EXPECT_LT((got.t - truth.t).norm(), 1e-12);
  EXPECT_LT((got.R * got.R.transpose() - Mat3::Identity()).norm(), 1e-14);
}

TEST(SlamPose, TheDepthTellsATurnFromASidewaysMove) {
  // A flat wall 2 m ahead, a small turn: with half-pixel noise on the
  // pixels, reprojection alone confuses the turn with a sideways move (the
  // error goes along that direction); the depth residual pins it down.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 639), v(0, 479), noise(-0.5, 0.5);
  const Rigid truth = motion(Vec3(0, 1, 0), 0.017, Vec3(0.016, 0, 0));
  std::vector<slam::Correspondence> with_depth, without_depth;
  for (int i = 0; i < 300; ++i) {
    const Vec3 p = kCamera.back_project(u(rng), v(rng), 2.0);
    const Vec3 q = truth.apply(p);
    const Vec2 px = kCamera.project(q) + Vec2(noise(rng), noise(rng));
    with_depth.push_back({p, px, kCamera.back_project(px.x(), px.y(), q.z()), true});
    without_depth.push_back({p, px, Vec3::Zero(), false});
  }
  std::vector<uint8_t> use(300, 1);
  const Rigid a = slam::refine_pose(with_depth.data(), 300, use.data(), kCamera, Rigid{}, 10);
  const Rigid b = slam::refine_pose(without_depth.data(), 300, use.data(), kCamera, Rigid{}, 10);
  const double error_with = (a.t - truth.t).norm(), error_without = (b.t - truth.t).norm();
  EXPECT_LT(error_with, 0.3e-3);
  EXPECT_LT(error_with * 3, error_without);
}

TEST(SlamPose, GaussNewtonConvergesQuadratically) {
  // From a start 2 degrees and 3 cm off, three steps reach the truth to
  // rounding: only with the right Jacobian.
  std::mt19937 rng(10);
  const Rigid truth = motion(Vec3(0.3, 1, 0.2), 0.05, Vec3(0.04, -0.01, 0.02));
  const auto c = exact_correspondences(scene_points(200, rng), truth);
  std::vector<uint8_t> use(c.size(), 1);
  Rigid start = truth;
  start.R = axis_angle(Vec3(1, 1, 0), 0.035) * start.R;
  start.t += Vec3(-0.02, 0.02, 0.01);
  const Rigid got =
      slam::refine_pose(c.data(), static_cast<unsigned>(c.size()), use.data(), kCamera, start, 3);
  EXPECT_LT(rotation_error(got.R, truth.R), 1e-9);
  EXPECT_LT((got.t - truth.t).norm(), 1e-9);
}

TEST(SlamPose, RansacStopsOnceAnAllInlierSampleIsLikely) {
  std::mt19937 rng(11);
  const Rigid truth = motion(Vec3(0, 1, 0), 0.03, Vec3(0.02, 0, 0));
  auto c = exact_correspondences(scene_points(200, rng), truth);
  std::vector<uint8_t> inlier(c.size());
  std::vector<uint16_t> scratch(c.size());
  const auto n = static_cast<unsigned>(c.size());
  // All inliers: the first sample explains every match, (1 - 1)^1 = 0.
  auto e = slam::estimate_pose(c.data(), n, kCamera, {}, 3, inlier.data(), scratch.data());
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.hypotheses, 1u);
  // Every second match wrong (w = 1/2): 0.875^34 = 0.0107 > 0.01 >= 0.875^35.
  for (size_t i = 0; i < c.size(); i += 2) c[i].pixel += Vec2(80, -70);
  slam::PoseParams lenient;
  lenient.min_inlier_ratio = 0.4;
  e = slam::estimate_pose(c.data(), n, kCamera, lenient, 3, inlier.data(), scratch.data());
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.inliers, 100u);
  EXPECT_EQ(e.hypotheses, 35u);
}

TEST(SlamPose, APoseFewMatchesAgreeWithIsRefused) {
  // 30 matches agree on a motion, 70 are scattered: 30 % support.
  std::mt19937 rng(12);
  const Rigid truth = motion(Vec3(0, 1, 0), 0.02, Vec3(0.01, 0, 0));
  auto c = exact_correspondences(scene_points(100, rng), truth);
  std::uniform_real_distribution<double> u(0, 639), v(0, 479), z(1, 4);
  for (size_t i = 30; i < c.size(); ++i) {
    c[i].pixel = Vec2(u(rng), v(rng));
    c[i].current = kCamera.back_project(c[i].pixel.x(), c[i].pixel.y(), z(rng));
  }
  std::vector<uint8_t> inlier(c.size());
  std::vector<uint16_t> scratch(c.size());
  const auto n = static_cast<unsigned>(c.size());
  slam::PoseParams params;
  params.hypotheses = 1000;
  EXPECT_FALSE(
      slam::estimate_pose(c.data(), n, kCamera, params, 4, inlier.data(), scratch.data()).ok);
  params.min_inlier_ratio = 0.25;
  const auto e =
      slam::estimate_pose(c.data(), n, kCamera, params, 4, inlier.data(), scratch.data());
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.inliers, 30u);
}

TEST(SlamPose, TooFewCorrespondencesGiveNoPose) {
  std::mt19937 rng(6);
  const Rigid truth = motion(Vec3(0, 1, 0), 0.02, Vec3(0.01, 0, 0));
  const slam::PoseParams params;
  const auto c = exact_correspondences(scene_points(params.min_inliers - 1, rng), truth);
  std::vector<uint8_t> inlier(c.size(), 1);
  std::vector<uint16_t> scratch(c.size());
  const slam::PoseEstimate e = slam::estimate_pose(
      c.data(), static_cast<unsigned>(c.size()), kCamera, params, 1, inlier.data(), scratch.data());
  EXPECT_FALSE(e.ok);
  for (uint8_t f : inlier) EXPECT_EQ(f, 0);
}

TEST(SlamPose, TheSameSeedGivesTheSameBits) {
  std::mt19937 rng(7);
  auto c = exact_correspondences(scene_points(200, rng),
                                 motion(Vec3(1, 1, 0), 0.05, Vec3(0.02, 0.01, 0)));
  for (size_t i = 0; i < c.size(); i += 4) c[i].pixel += Vec2(60, 60);
  std::vector<uint8_t> inlier(c.size());
  std::vector<uint16_t> scratch(c.size());
  const auto n = static_cast<unsigned>(c.size());
  const auto a = slam::estimate_pose(c.data(), n, kCamera, {}, 99, inlier.data(), scratch.data());
  const auto b = slam::estimate_pose(c.data(), n, kCamera, {}, 99, inlier.data(), scratch.data());
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(0, std::memcmp(a.current_from_reference.R.data(), b.current_from_reference.R.data(),
                           sizeof(double) * 9));
  EXPECT_EQ(0, std::memcmp(a.current_from_reference.t.data(), b.current_from_reference.t.data(),
                           sizeof(double) * 3));
}

// A world of points seen by a camera along a path: the tracker's input as
// the platform gives it (integer keypoints, a 16-bit depth image).
class World {
 public:
  explicit World(unsigned n) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> x(-3, 3), y(-2, 2), z(2.5, 5);
    for (unsigned i = 0; i < n; ++i) points_.push_back(Vec3(x(rng), y(rng), z(rng)));
  }
  struct Frame {
    std::vector<slam::Pixel> keypoints;
    std::vector<unsigned> ids;  // which world point each keypoint is
    std::vector<uint16_t> depth = std::vector<uint16_t>(640 * 480, 0);
    slam::DepthImage image() const { return {depth.data(), 640, 480, 640, 1.0 / 5000}; }
  };
  Frame see(const Rigid& world_from_camera) const {
    Frame f;
    const Rigid camera_from_world = world_from_camera.inverse();
    for (unsigned i = 0; i < points_.size(); ++i) {
      const Vec3 p = camera_from_world.apply(points_[i]);
      if (p.z() <= 0.1) continue;
      const Vec2 px = kCamera.project(p).array().round();
      if (px.x() < 0 || px.y() < 0 || px.x() > 639 || px.y() > 479) continue;
      const slam::Pixel k{static_cast<uint16_t>(px.x()), static_cast<uint16_t>(px.y())};
      uint16_t& d = f.depth[k.y * 640u + k.x];
      if (d != 0) continue;  // one keypoint a pixel
      d = static_cast<uint16_t>(std::lround(p.z() * 5000));
      f.keypoints.push_back(k);
      f.ids.push_back(i);
    }
    return f;
  }

 private:
  std::vector<Vec3> points_;
};

// Matches of the keyframe's keypoints by world point id.
std::vector<uint16_t> matches(const World::Frame& keyframe, const World::Frame& current) {
  std::vector<uint16_t> out(keyframe.keypoints.size(), slam::kNoMatch);
  for (size_t q = 0; q < keyframe.ids.size(); ++q)
    for (size_t m = 0; m < current.ids.size(); ++m)
      if (keyframe.ids[q] == current.ids[m]) out[q] = static_cast<uint16_t>(m);
  return out;
}

TEST(SlamTracker, AtRestThePoseDoesNotDriftAndTheKeyframeStays) {
  const World world(400);
  slam::Tracker tracker(kCamera, {});
  const World::Frame f = world.see(Rigid{});
  slam::TrackResult first, r;
  ASSERT_TRUE(tracker.track(f.keypoints.data(), static_cast<unsigned>(f.keypoints.size()),
                            f.image(), nullptr, 0, &first));
  EXPECT_TRUE(first.keyframe);
  EXPECT_FALSE(first.lost);
  const std::vector<uint16_t> m = matches(f, f);
  std::vector<Rigid> poses;
  for (uint32_t frame = 1; frame <= 30; ++frame) {
    ASSERT_TRUE(tracker.track(f.keypoints.data(), static_cast<unsigned>(f.keypoints.size()),
                              f.image(), m.data(), frame, &r));
    EXPECT_FALSE(r.keyframe) << frame;
    EXPECT_FALSE(r.lost) << frame;
    poses.push_back(r.world_from_camera);
  }
  // Each frame against the same keyframe: no accumulation.
  for (const Rigid& p : poses) {
    EXPECT_LT(p.t.norm(), 1e-3);
    EXPECT_LT((p.t - poses.front().t).norm(), 1e-4);
  }
}

TEST(SlamTracker, AMovingCameraChainsKeyframesAlongItsPath) {
  const World world(600);
  slam::Tracker tracker(kCamera, {});
  World::Frame keyframe;
  unsigned keyframes = 0;
  Rigid truth, last;
  for (uint32_t frame = 0; frame < 40; ++frame) {
    // 1 cm and 0.4 degree a frame: 40 cm and 16 degrees in all.
    truth = motion(Vec3(0, 1, 0), 0.007 * frame, Vec3(0.01 * frame, 0, 0.002 * frame));
    const World::Frame f = world.see(truth);
    const std::vector<uint16_t> m = frame ? matches(keyframe, f) : std::vector<uint16_t>();
    slam::TrackResult r;
    ASSERT_TRUE(tracker.track(f.keypoints.data(), static_cast<unsigned>(f.keypoints.size()),
                              f.image(), frame ? m.data() : nullptr, frame, &r));
    EXPECT_FALSE(r.lost) << frame;
    if (r.keyframe) {
      keyframe = f;
      ++keyframes;
    }
    last = r.world_from_camera;
    EXPECT_LT((last.t - truth.t).norm(), 0.01) << frame;
  }
  // 10 cm or 5 degrees between keyframes: about one in eight frames.
  EXPECT_GE(keyframes, 4u);
  EXPECT_LE(keyframes, 10u);
  EXPECT_LT(rotation_error(last.R, truth.R), 0.01);
}

TEST(SlamTracker, AKeyframeIsTakenBeforeTheMotionLeavesTheMatchersReach) {
  // A turn of 10 pixels a frame at the image centre (at f = 525): after
  // frame 1 the keypoints have moved about 11 px on average and the next
  // frame is predicted at 22 (< 24); after frame 2 at 33 (> 24).
  const World world(600);
  slam::TrackerParams params;
  params.max_flow_pixels = 24;
  for (const bool rule : {true, false}) {
    if (!rule) params.max_flow_pixels = 0;
    slam::Tracker tracker(kCamera, params);
    World::Frame keyframe;
    std::vector<uint32_t> keyframes;
    for (uint32_t frame = 0; frame < 4; ++frame) {
      const World::Frame f = world.see(motion(Vec3(0, 1, 0), 10.0 / 525 * frame, Vec3::Zero()));
      const std::vector<uint16_t> m = frame ? matches(keyframe, f) : std::vector<uint16_t>();
      slam::TrackResult r;
      ASSERT_TRUE(tracker.track(f.keypoints.data(), static_cast<unsigned>(f.keypoints.size()),
                                f.image(), frame ? m.data() : nullptr, frame, &r));
      ASSERT_FALSE(r.lost);
      if (frame == 1) {
        // 10 px at the centre, up to 1.4 times that at the sides: below
        // 12, so twice it is still within the 24.
        EXPECT_GT(r.flow_pixels, 10);
        EXPECT_LT(r.flow_pixels, 12);
      }
      if (r.keyframe) {
        keyframe = f;
        keyframes.push_back(frame);
      }
    }
    if (rule)
      EXPECT_EQ(keyframes, (std::vector<uint32_t>{0, 2}));
    else
      EXPECT_EQ(keyframes, (std::vector<uint32_t>{0}));
  }
}

TEST(SlamTracker, AFrameWithoutDepthHoldsThePoseAndIsLost) {
  const World world(400);
  slam::Tracker tracker(kCamera, {});
  World::Frame f0 = world.see(Rigid{});
  slam::TrackResult r;
  ASSERT_TRUE(tracker.track(f0.keypoints.data(), static_cast<unsigned>(f0.keypoints.size()),
                            f0.image(), nullptr, 0, &r));
  const Rigid moved = motion(Vec3(0, 1, 0), 0.01, Vec3(0.02, 0, 0));
  World::Frame f1 = world.see(moved);
  ASSERT_TRUE(tracker.track(f1.keypoints.data(), static_cast<unsigned>(f1.keypoints.size()),
                            f1.image(), matches(f0, f1).data(), 1, &r));
  ASSERT_FALSE(r.lost);
  const bool first_was_keyframe = r.keyframe;
  const Rigid held = r.world_from_camera;
  // Frame 2: all depth zero, so no correspondence has current depth.
  World::Frame f2 = world.see(motion(Vec3(0, 1, 0), 0.02, Vec3(0.04, 0, 0)));
  std::fill(f2.depth.begin(), f2.depth.end(), 0);
  ASSERT_TRUE(tracker.track(f2.keypoints.data(), static_cast<unsigned>(f2.keypoints.size()),
                            f2.image(), matches(first_was_keyframe ? f1 : f0, f2).data(), 2, &r));
  EXPECT_TRUE(r.lost);
  EXPECT_TRUE(r.world_from_camera.t.allFinite() && r.world_from_camera.R.allFinite());
  EXPECT_EQ(r.world_from_camera.t, held.t);
  EXPECT_FALSE(r.keyframe);  // no depth: it cannot anchor the tracking
  // Frame 3 tracks against the keyframe before the bad frame, from the
  // true pose on (nothing carried over from frame 2).
  const World::Frame& keyframe = first_was_keyframe ? f1 : f0;
  const Rigid truth3 = motion(Vec3(0, 1, 0), 0.03, Vec3(0.06, 0, 0));
  World::Frame f3 = world.see(truth3);
  ASSERT_TRUE(tracker.track(f3.keypoints.data(), static_cast<unsigned>(f3.keypoints.size()),
                            f3.image(), matches(keyframe, f3).data(), 3, &r));
  EXPECT_FALSE(r.lost);
  EXPECT_LT((r.world_from_camera.t - truth3.t).norm(), 2e-3);
}

TEST(SlamTracker, AMatchIndexOutOfRangeIsRefused) {
  const World world(100);
  slam::Tracker tracker(kCamera, {});
  const World::Frame f = world.see(Rigid{});
  slam::TrackResult r;
  const auto n = static_cast<unsigned>(f.keypoints.size());
  ASSERT_TRUE(tracker.track(f.keypoints.data(), n, f.image(), nullptr, 0, &r));
  std::vector<uint16_t> m(n, slam::kNoMatch);
  m[0] = static_cast<uint16_t>(n);
  EXPECT_FALSE(tracker.track(f.keypoints.data(), n, f.image(), m.data(), 1, &r));
}

}  // namespace
