#include "geometry.h"

namespace slam {

Mat3 cayley(const Vec3& c) {
  const double n2 = c.squaredNorm();
  const Mat3 m = (1.0 - n2) * Mat3::Identity() + 2.0 * (c * c.transpose()) + 2.0 * skew(c);
  return m / (1.0 + n2);
}

bool align_rigid(const Vec3* from, const Vec3* to, unsigned n, Rigid* out) {
  if (n < 3) return false;
  Vec3 mean_from = Vec3::Zero(), mean_to = Vec3::Zero();
  for (unsigned i = 0; i < n; ++i) {
    mean_from += from[i];
    mean_to += to[i];
  }
  mean_from /= n;
  mean_to /= n;
  Mat3 covariance = Mat3::Zero();
  for (unsigned i = 0; i < n; ++i)
    covariance += (to[i] - mean_to) * (from[i] - mean_from).transpose();
  covariance /= n;
  const Eigen::JacobiSVD<Mat3> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 s = svd.singularValues();
  // Rank 2 at least (three points not on a line): the second singular value
  // against the first, scale-free.
  if (!(s(0) > 0) || s(1) <= 1e-9 * s(0)) return false;
  Mat3 sign = Mat3::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) sign(2, 2) = -1;
  out->R = svd.matrixU() * sign * svd.matrixV().transpose();
  out->t = mean_to - out->R * mean_from;
  return true;
}

}  // namespace slam
