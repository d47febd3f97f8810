// Camera geometry shared by the image sources, the ground-truth writer and
// (later) the SLAM evaluation: rigid poses and pinhole intrinsics, OpenCV
// conventions (camera x right, y down, z forward; pixel centres at integer
// coordinates).
#pragma once

#include <opencv2/core.hpp>

namespace vp {

// Camera to world: p_world = R * p_camera + t (the TUM ground-truth convention).
struct Pose {
  cv::Matx33d R = cv::Matx33d::eye();
  cv::Vec3d t{0, 0, 0};

  cv::Vec3d to_camera(const cv::Vec3d& world) const { return R.t() * (world - t); }
};

// Unit quaternion (qx, qy, qz, qw) of a rotation matrix, qw >= 0.
cv::Vec4d quaternion_of(const cv::Matx33d& R);
cv::Matx33d rotation_of(const cv::Vec4d& q);

struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;

  // A horizontal field of view over `width` pixels, square pixels, centred.
  static PinholeIntrinsics from_fov(int width, int height, double horizontal_fov_deg);
  cv::Vec2d project(const cv::Vec3d& camera_point) const {
    return {fx * camera_point[0] / camera_point[2] + cx,
            fy * camera_point[1] / camera_point[2] + cy};
  }
  cv::Vec3d ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
};

}  // namespace vp
