// The synthetic source's renderer against its own ground truth: the scene's
// texture corners, projected with the ground-truth pose and intrinsics, land
// within 0.5 px of where the rendered image has them (found by OpenCV's
// sub-pixel corner refinement, on the saddle-shaped corners where it is
// unbiased), and the depth image there agrees with the point's depth within
// 1 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <opencv2/imgproc.hpp>

#include "vp/camera/geometry.h"
#include "vp/camera/synthetic_scene.h"

namespace {

struct Checked {
  size_t corners = 0;
  double worst_px = 0, worst_depth_m = 0;
};

// Bilinear interpolation of the depth image (metres) at (u, v).
double depth_at(const cv::Mat& depth, double u, double v) {
  const int x = static_cast<int>(std::floor(u)), y = static_cast<int>(std::floor(v));
  const double a = u - x, b = v - y;
  auto d = [&](int yy, int xx) {
    return depth.at<uint16_t>(yy, xx) / vp::SyntheticScene::kDepthScale;
  };
  return (1 - a) * (1 - b) * d(y, x) + a * (1 - b) * d(y, x + 1) + (1 - a) * b * d(y + 1, x) +
         a * b * d(y + 1, x + 1);
}

Checked check_frame(const vp::SyntheticScene& scene, const vp::Pose& pose,
                    const vp::PinholeIntrinsics& k) {
  cv::Mat grey, depth;
  scene.render(pose, k, grey, depth);
  Checked result;
  for (const auto& corner : scene.corners()) {
    const auto& face = scene.faces()[static_cast<size_t>(corner.face)];
    const cv::Vec3d pc = pose.to_camera(corner.point);
    if (pc[2] < 0.3) continue;
    const cv::Vec2d uv = k.project(pc);
    if (uv[0] < 10 || uv[1] < 10 || uv[0] > k.width - 11 || uv[1] > k.height - 11) continue;
    // Visible: the first surface along the ray from the camera is this corner's face, at it.
    const cv::Vec3d to_point = corner.point - pose.t;
    const double distance = cv::norm(to_point);
    const cv::Vec3d direction = to_point / distance;
    int hit_face = -1;
    const double t = scene.intersect(pose.t, direction, &hit_face);
    if (hit_face != corner.face || std::abs(t - distance) > 1e-6) continue;
    // ... and so is everything in the refinement window around it (no occluding edge).
    bool window_on_face = true;
    for (int dy = -6; dy <= 6; dy += 3) {
      for (int dx = -6; dx <= 6; dx += 3) {
        int f = -1;
        scene.intersect(pose.t, pose.R * k.ray(uv[0] + dx, uv[1] + dy), &f);
        window_on_face = window_on_face && f == corner.face;
      }
    }
    if (!window_on_face) continue;
    // Not too oblique, cells at least 10 px across in the image, and contrast
    // across all four cell boundaries, so the corner is well defined.
    if (std::abs(direction[face.axis]) < 0.5) continue;
    cv::Vec3d du(0, 0, 0), dv(0, 0, 0);
    du[face.u_axis] = face.cell;
    dv[face.v_axis] = face.cell;
    if (cv::norm(k.project(pose.to_camera(corner.point + du)) - uv) < 10 ||
        cv::norm(k.project(pose.to_camera(corner.point + dv)) - uv) < 10)
      continue;
    const int a = scene.texture(corner.face, corner.point + 0.5 * (du + dv)),
              b = scene.texture(corner.face, corner.point + 0.5 * (-du + dv)),
              c = scene.texture(corner.face, corner.point + 0.5 * (du - dv)),
              d = scene.texture(corner.face, corner.point + 0.5 * (-du - dv));
    // A saddle (X-junction: diagonal cells both brighter than the other two):
    // sub-pixel refinement is unbiased there; at L- and T-junctions of
    // unequal contrasts its gradient model pulls the estimate off the corner.
    const bool saddle =
        std::min(a, d) > std::max(b, c) + 30 || std::max(a, d) + 30 < std::min(b, c);
    if (!saddle) continue;

    std::vector<cv::Point2f> found{
        cv::Point2f(static_cast<float>(uv[0]), static_cast<float>(uv[1]))};
    cv::cornerSubPix(grey, found, cv::Size(4, 4), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100, 1e-4));
    const double error_px = std::hypot(found[0].x - uv[0], found[0].y - uv[1]);
    const double error_m = std::abs(depth_at(depth, uv[0], uv[1]) - pc[2]);
    EXPECT_LT(error_px, 0.5) << "corner " << corner.point << " at " << uv << " found " << found[0]
                             << " levels " << a << " " << b << " " << c << " " << d;
    EXPECT_LT(error_m, 1e-3) << "corner " << corner.point << " at " << uv;
    result.worst_px = std::max(result.worst_px, error_px);
    result.worst_depth_m = std::max(result.worst_depth_m, error_m);
    ++result.corners;
  }
  return result;
}

}  // namespace

TEST(SyntheticScene, ProjectedCornersLandWhereTheRendererDrewThem) {
  const vp::PinholeIntrinsics k = vp::PinholeIntrinsics::from_fov(640, 480, 60);
  const vp::SyntheticScene scene("room_box", 7);
  size_t corners = 0;
  double worst_px = 0, worst_m = 0;
  for (const char* kind : {"circle", "line", "shake", "rotation"}) {
    const vp::Trajectory trajectory(kind, 0.5, 7);
    for (double t : {0.0, 1.3, 2.9}) {
      const Checked c = check_frame(scene, trajectory.at(t), k);
      EXPECT_GT(c.corners, 5u) << kind << " at " << t << " s";
      corners += c.corners;
      worst_px = std::max(worst_px, c.worst_px);
      worst_m = std::max(worst_m, c.worst_depth_m);
    }
  }
  EXPECT_GT(corners, 200u);
  std::printf("checked %zu corners: worst %.3f px, %.3f mm\n", corners, worst_px, worst_m * 1e3);
}

TEST(SyntheticScene, RowRendererDrawsWhatCastingEveryRayDraws) {
  // render() finds each sample's face from the row's face intervals; the
  // reference casts every sample's ray against every face. They may part
  // only where a sample lies within rounding of a cell or face edge: a few
  // edge pixels by one sample's share, and depth by one unit.
  const vp::SyntheticScene scene("room_box", 3);
  size_t pixels = 0, grey_differ = 0, depth_differ = 0;
  double worst_grey = 0, worst_depth = 0;
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1241, 376}, std::pair{753, 481}}) {
    const vp::PinholeIntrinsics k = vp::PinholeIntrinsics::from_fov(w, h, 60);
    for (const char* kind : {"circle", "line", "shake", "rotation"}) {
      const vp::Trajectory trajectory(kind, 0.5, 3);
      for (double t : {0.0, 0.7, 2.3, 5.1}) {
        cv::Mat grey, depth, ref_grey, ref_depth;
        const vp::Pose pose = trajectory.at(t);
        scene.render(pose, k, grey, depth);
        scene.render_reference(pose, k, ref_grey, ref_depth);
        cv::Mat dg, dd;
        cv::absdiff(grey, ref_grey, dg);
        cv::absdiff(depth, ref_depth, dd);
        pixels += grey.total();
        grey_differ += static_cast<size_t>(cv::countNonZero(dg));
        depth_differ += static_cast<size_t>(cv::countNonZero(dd));
        worst_grey = std::max(worst_grey, cv::norm(dg, cv::NORM_INF));
        worst_depth = std::max(worst_depth, cv::norm(dd, cv::NORM_INF));
        // Nothing but the room and the box: every pixel sees a surface.
        EXPECT_EQ(cv::countNonZero(depth == 0), 0) << kind << " at " << t;
      }
    }
  }
  std::printf("%zu pixels: grey differs at %zu (worst %.0f), depth at %zu (worst %.0f)\n", pixels,
              grey_differ, worst_grey, depth_differ, worst_depth);
  EXPECT_LE(grey_differ, pixels / 10000);  // 0.01 %
  EXPECT_LE(worst_grey, 215.0 / 16 + 1);   // one sample of 16 in the neighbouring cell
  EXPECT_LE(depth_differ, pixels / 10000);
  EXPECT_LE(worst_depth, 1.0);
}

TEST(SyntheticScene, RunsTheRendererSkipsAreWhatEverySampleSees) {
  // render() evaluates a row's samples only near its cells' edges and fills
  // the runs between; without its guess of where a cell ends it skips as far
  // as it may and halves until the skip is proved (the proof on its own);
  // kEverySample evaluates every one. Bit for bit equal, from the
  // trajectories and from poses that stress the proof:
  // a plane seen at grazing angles, a camera 1 cm from a wall, the box seen
  // from close by, a rolled camera, and odd sizes.
  std::vector<vp::Pose> poses;
  for (const char* kind : {"circle", "line", "shake", "rotation"}) {
    const vp::Trajectory trajectory(kind, 0.5, 5);
    for (double t : {0.0, 1.3, 4.4}) poses.push_back(trajectory.at(t));
  }
  auto pose_at = [](cv::Vec3d at, double yaw_deg, double pitch_deg, double roll_deg) {
    vp::Pose p;
    p.t = at;
    p.R = vp::look_rotation(yaw_deg * CV_PI / 180, pitch_deg * CV_PI / 180, roll_deg * CV_PI / 180);
    return p;
  };
  poses.push_back(pose_at({2.99, 0.0, 1.5}, 90, 0, 0));      // along the wall, 1 cm from it
  poses.push_back(pose_at({0.0, 0.0, 0.05}, 0, -2, 0));      // 5 cm above the floor, grazing
  poses.push_back(pose_at({0.0, 0.0, 2.9}, 45, 1, 0));       // under the ceiling, grazing
  poses.push_back(pose_at({0.3, 0.3, 1.0}, 45, -30, 0));     // the box's edge from close by
  poses.push_back(pose_at({-2.5, -2.5, 1.5}, 45, -10, 33));  // rolled, towards the room's corner
  poses.push_back(pose_at({0.0, 0.0, 1.5}, 0, -89, 0));      // nearly straight down
  using Sampling = vp::SyntheticScene::Sampling;
  const vp::SyntheticScene scene("room_box", 5);
  size_t pixels = 0;
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1241, 376}, std::pair{97, 61}}) {
    const vp::PinholeIntrinsics k = vp::PinholeIntrinsics::from_fov(w, h, 60);
    for (size_t i = 0; i < poses.size(); ++i) {
      cv::Mat grey, depth, every_grey, every_depth, grey_alone;
      scene.render_with(Sampling::kEverySample, poses[i], k, every_grey, &every_depth);
      scene.render_grey(poses[i], k, grey_alone);
      EXPECT_EQ(cv::countNonZero(grey_alone != every_grey), 0)
          << "grey alone " << w << "x" << h << " pose " << i;
      for (const Sampling sampling : {Sampling::kRuns, Sampling::kRunsUnguided}) {
        scene.render_with(sampling, poses[i], k, grey, &depth);
        const char* name = sampling == Sampling::kRuns ? "runs" : "unguided runs";
        EXPECT_EQ(cv::countNonZero(grey != every_grey), 0)
            << name << " " << w << "x" << h << " pose " << i;
        EXPECT_EQ(cv::countNonZero(depth != every_depth), 0)
            << name << " " << w << "x" << h << " pose " << i;
      }
      pixels += grey.total();
    }
  }
  std::printf("%zu pixels identical\n", pixels);
}

TEST(SyntheticScene, TheSeedPicksTheTextureAndTheSameSeedRepeatsIt) {
  const vp::PinholeIntrinsics k = vp::PinholeIntrinsics::from_fov(160, 120, 60);
  const vp::Pose pose = vp::Trajectory("circle", 0.5, 1).at(0.4);
  cv::Mat a, b, c, depth;
  vp::SyntheticScene("room", 1).render(pose, k, a, depth);
  vp::SyntheticScene("room", 1).render(pose, k, b, depth);
  vp::SyntheticScene("room", 2).render(pose, k, c, depth);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
}

TEST(Geometry, QuaternionsAndRotationsRoundTrip) {
  for (double yaw : {0.0, 1.0, 2.5, -2.0}) {
    for (double pitch : {-0.5, 0.0, 0.3}) {
      const cv::Matx33d R = vp::look_rotation(yaw, pitch, 0.2);
      EXPECT_NEAR(cv::determinant(R), 1.0, 1e-12);
      EXPECT_LT(cv::norm(vp::rotation_of(vp::quaternion_of(R)) - R, cv::NORM_INF), 1e-12);
    }
  }
  // The camera looks along +z of its frame: yaw 0, pitch 0 looks along world +x.
  const cv::Matx33d R = vp::look_rotation(0, 0, 0);
  EXPECT_LT(cv::norm(R * cv::Vec3d(0, 0, 1) - cv::Vec3d(1, 0, 0)), 1e-12);
  EXPECT_LT(cv::norm(R * cv::Vec3d(0, 1, 0) - cv::Vec3d(0, 0, -1)),
            1e-12);  // image down = world down
}

TEST(SyntheticScene, DepthUnitsRoundLikeStdRoundAndClampAt65535) {
  // Halves (which a depth hits only rarely in a frame), their neighbours one
  // ulp away, whole numbers, the clamp and what lies beyond it.
  std::vector<double> units = {0.0,     0.25,    0.5,     1.0,     65534.5,
                               65535.0, 65535.4, 65535.5, 70000.0, 1e300};
  for (int n = 0; n < 65600; n += 7) {
    const double half = n + 0.5;
    units.push_back(half);
    units.push_back(std::nextafter(half, 0.0));
    units.push_back(std::nextafter(half, 1e9));
    units.push_back(static_cast<double>(n));
  }
  for (const double u : units) {
    const auto expected = static_cast<uint16_t>(std::min(65535.0, std::round(u)));
    ASSERT_EQ(vp::SyntheticScene::depth_units(u), expected) << std::setprecision(17) << u;
  }
}
