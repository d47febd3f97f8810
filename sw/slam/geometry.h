// The SLAM firmware's geometry (fixed-size Eigen, double, no heap): the
// pinhole camera, rigid motions, back-projection, Umeyama's least-squares
// alignment and the Cayley rotation the refinement updates with. Only +, -,
// *, / and sqrt (IEEE-exact everywhere): the ISS and the host compute the
// same bits (no libm sin/cos/atan, whose last bits differ between newlib and
// glibc). The same source builds for the Cortex-A9 and for the host.
#pragma once

#include <Eigen/Dense>
#include <cstdint>

namespace slam {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat2 = Eigen::Matrix2d;

// OpenCV conventions: x right, y down, z forward; pixel centres at integers.
struct Camera {
  double fx = 0, fy = 0, cx = 0, cy = 0;

  Vec2 project(const Vec3& p) const { return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy}; }
  // The point at depth `z` (metres, along the optical axis) behind pixel (u, v).
  Vec3 back_project(double u, double v, double z) const {
    return {(u - cx) / fx * z, (v - cy) / fy * z, z};
  }
};

// p_to = R * p_from + t.
struct Rigid {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();

  Vec3 apply(const Vec3& p) const { return R * p + t; }
  Rigid inverse() const {
    Rigid out;
    out.R = R.transpose();
    out.t = -(out.R * t);
    return out;
  }
  // (*this) after `first`: p -> R (R1 p + t1) + t.
  Rigid after(const Rigid& first) const {
    Rigid out;
    out.R = R * first.R;
    out.t = R * first.t + t;
    return out;
  }
};

// The cross-product matrix: skew(a) * b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

// The rotation of Cayley parameters c: ((1 - |c|^2) I + 2 c c^T + 2 [c]x) /
// (1 + |c|^2), a rotation by 2 atan|c| about c (so c = w / 2 is the rotation
// vector w to second order). Rational: exact to rounding, no trigonometry.
Mat3 cayley(const Vec3& c);

// Umeyama's least-squares rigid motion (no scale) with to[i] ~ R from[i] + t
// for n >= 3 point pairs (the SVD of their cross-covariance, the reflection
// corrected). False when the points are degenerate (all on a line).
bool align_rigid(const Vec3* from, const Vec3* to, unsigned n, Rigid* out);

// The rotation's angle as its cosine, (trace - 1) / 2: 1 for none.
inline double rotation_cosine(const Mat3& R) {
  return (R.trace() - 1.0) / 2.0;
}

}  // namespace slam
