#include "ekf.h"

#include <cmath>

namespace slam {

namespace {

using Mat4 = Eigen::Matrix4d;
using Mat34 = Eigen::Matrix<double, 3, 4>;

// q (x) p = left(q) p = right(p) q.
Mat4 left_product(const Quat& q) {
  Mat4 m;
  m << q(0), -q(1), -q(2), -q(3), q(1), q(0), -q(3), q(2), q(2), q(3), q(0), -q(1), q(3), -q(2),
      q(1), q(0);
  return m;
}

Mat4 right_product(const Quat& p) {
  Mat4 m;
  m << p(0), -p(1), -p(2), -p(3), p(1), p(0), p(3), -p(2), p(2), -p(3), p(0), p(1), p(3), p(2),
      -p(1), p(0);
  return m;
}

// d/dq of R(q) d (conjugate: of R(q)^T d), by the quadratic formula.
Mat34 rotate_jacobian(const Quat& q, const Vec3& d, bool conjugate) {
  const double w = q(0);
  const Vec3 u = q.tail<3>();
  const double s = conjugate ? -1.0 : 1.0;
  Mat34 J;
  J.col(0) = 2 * w * d + s * 2 * u.cross(d);
  J.rightCols<3>() = -2 * d * u.transpose() + 2 * u.dot(d) * Mat3::Identity() +
                     2 * u * d.transpose() - s * 2 * w * skew(d);
  return J;
}

// The pinhole projection's Jacobian at camera point p.
Eigen::Matrix<double, 2, 3> projection_jacobian(const Camera& k, const Vec3& p) {
  const double iz = 1.0 / p.z();
  Eigen::Matrix<double, 2, 3> J;
  J << k.fx * iz, 0, -k.fx * p.x() * iz * iz, 0, k.fy * iz, -k.fy * p.y() * iz * iz;
  return J;
}

// P = (P + P^T) / 2 in place (an expression would alias).
void symmetrise(CovarianceMap P) {
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    for (Eigen::Index j = i + 1; j < P.cols(); ++j) P(i, j) = P(j, i) = 0.5 * (P(i, j) + P(j, i));
}

}  // namespace

Mat3 rotation_of(const Quat& q) {
  const double w = q(0);
  const Vec3 u = q.tail<3>();
  return (w * w - u.squaredNorm()) * Mat3::Identity() + 2 * u * u.transpose() + 2 * w * skew(u);
}

Quat quat_product(const Quat& a, const Quat& b) {
  return left_product(a) * b;
}

Ekf::Ekf(const Camera& camera, const EkfParams& params) : camera_(camera), params_(params) {
  reset(0, 0);
}

void Ekf::reset(double velocity_sigma, double angular_velocity_sigma) {
  landmarks_ = 0;
  states_ = kCameraStates;
  x_ = StateVector::Zero(kCameraStates);
  x_(3) = 1;  // the identity rotation
  CovarianceMap P = P_();
  P.setZero();
  P.block<3, 3>(7, 7).diagonal().setConstant(velocity_sigma * velocity_sigma);
  P.block<3, 3>(10, 10).diagonal().setConstant(angular_velocity_sigma * angular_velocity_sigma);
}

Rigid Ekf::pose() const {
  Rigid p;
  p.R = rotation_of(orientation());
  p.t = position();
  return p;
}

void Ekf::predict(double dt) {
  const Quat q = orientation();
  const Vec3 w = x_.segment<3>(10);
  // The rotation over dt: the normalised (1, w dt / 2).
  Quat n;
  n << 1, w * (dt / 2);
  const double norm = n.norm();
  const Quat qw = n / norm;
  // d qw / d w = (I - qw qw^T) / |n| [0; I] dt / 2.
  const Eigen::Matrix<double, 4, 3> dqw_dw =
      ((Mat4::Identity() - qw * qw.transpose()) / norm).rightCols<3>() * (dt / 2);
  x_.segment<3>(0) += x_.segment<3>(7) * dt;
  x_.segment<4>(3) = quat_product(q, qw);

  Eigen::Matrix<double, kCameraStates, kCameraStates> F =
      Eigen::Matrix<double, kCameraStates, kCameraStates>::Identity();
  F.block<3, 3>(0, 7) = Mat3::Identity() * dt;
  F.block<4, 4>(3, 3) = right_product(qw);
  const Eigen::Matrix<double, 4, 3> dq_dw = left_product(q) * dqw_dw;
  F.block<4, 3>(3, 10) = dq_dw;
  // The velocities' random impulses V = a dt, W = alpha dt over the step.
  Eigen::Matrix<double, kCameraStates, 6> G = Eigen::Matrix<double, kCameraStates, 6>::Zero();
  G.block<3, 3>(0, 0) = Mat3::Identity() * dt;
  G.block<4, 3>(3, 3) = dq_dw;
  G.block<3, 3>(7, 0) = Mat3::Identity();
  G.block<3, 3>(10, 3) = Mat3::Identity();
  const double v2 = params_.linear_acceleration_sigma * dt * params_.linear_acceleration_sigma * dt;
  const double w2 =
      params_.angular_acceleration_sigma * dt * params_.angular_acceleration_sigma * dt;
  Eigen::Matrix<double, 6, 1> q_diag;
  q_diag << v2, v2, v2, w2, w2, w2;

  CovarianceMap P = P_();
  const Eigen::Matrix<double, kCameraStates, kCameraStates> Pcc =
      P.topLeftCorner<kCameraStates, kCameraStates>();
  P.topLeftCorner<kCameraStates, kCameraStates>() =
      F * Pcc * F.transpose() + G * q_diag.asDiagonal() * G.transpose();
  const int rest = states() - kCameraStates;
  if (rest > 0) {
    // Camera-landmark blocks: F P_cl, and its transpose.
    Eigen::Matrix<double, kCameraStates, Eigen::Dynamic, 0, kCameraStates,
                  kMaxStates - kCameraStates>
        cl = F * P.topRightCorner(kCameraStates, rest);
    P.topRightCorner(kCameraStates, rest) = cl;
    P.bottomLeftCorner(rest, kCameraStates) = cl.transpose();
  }
  symmetrise(P);
}

Vec3 Ekf::landmark_point(int i) const {
  const int k = offset_[i];
  if (is_point(i)) return x_.segment<3>(k);
  const Vec3 m(x_(k + 3), x_(k + 4), 1.0);
  return x_.segment<3>(k) + anchor_rotation_[i] * m / x_(k + 5);
}

double Ekf::landmark_inverse_depth(int i) const {
  if (is_point(i)) return 1.0 / (landmark_point(i) - position()).norm();
  return x_(offset_[i] + 5);
}

bool Ekf::observe(int i, ObservationModel* out) const {
  const int k = offset_[i];
  const Vec3 r = position();
  const Quat q = orientation();
  const Mat3 M = rotation_of(q).transpose();
  // d: the ray to the landmark in the world, scaled by rho for inverse depth
  // (the projection does not see the scale).
  Vec3 d;
  double rho = 1.0;
  if (is_point(i)) {
    d = x_.segment<3>(k) - r;
  } else {
    rho = x_(k + 5);
    d = rho * (x_.segment<3>(k) - r) + anchor_rotation_[i] * Vec3(x_(k + 3), x_(k + 4), 1.0);
  }
  const Vec3 c = M * d;
  if (!(c.z() > 1e-6 * d.norm())) return false;
  out->pixel = camera_.project(c);
  out->offset = k;
  out->size = size_[i];
  const Eigen::Matrix<double, 2, 3> Jp = projection_jacobian(camera_, c);
  const Eigen::Matrix<double, 2, 3> JpM = Jp * M;
  out->camera.leftCols<3>() = -rho * JpM;
  out->camera.rightCols<4>() = Jp * rotate_jacobian(q, d, true);
  out->landmark.setZero();
  out->landmark.leftCols<3>() = rho * JpM;
  if (!is_point(i)) {
    const Mat3& Ra = anchor_rotation_[i];
    out->landmark.col(3) = JpM * Ra.col(0);
    out->landmark.col(4) = JpM * Ra.col(1);
    out->landmark.col(5) = JpM * (x_.segment<3>(k) - r);
  }
  return true;
}

bool Ekf::observe(int i, Vec2* pixel, ObservationJacobian* H) const {
  ObservationModel m;
  if (!observe(i, &m)) return false;
  *pixel = m.pixel;
  if (!H) return true;
  *H = ObservationJacobian::Zero(2, states());
  H->leftCols<7>() = m.camera;
  H->middleCols(m.offset, m.size) = m.landmark.leftCols(m.size);
  return true;
}

bool Ekf::innovation(int i, Vec2* pixel, Mat2* S) const {
  ObservationModel m;
  if (!observe(i, &m)) return false;
  *pixel = m.pixel;
  const ConstCovarianceMap P = covariance();
  const int k = m.offset, n = m.size;
  const auto Hl = m.landmark.leftCols(n);
  const Mat2 cc = m.camera * P.topLeftCorner<7, 7>() * m.camera.transpose();
  const Mat2 cl = m.camera * P.block(0, k, 7, n) * Hl.transpose();
  const Mat2 ll = Hl * P.block(k, k, n, n) * Hl.transpose();
  *S = cc + cl + cl.transpose() + ll;
  S->diagonal().array() += params_.pixel_sigma * params_.pixel_sigma;
  return true;
}

bool Ekf::add_landmark(const Vec2& pixel) {
  return add_landmark(pixel, params_.initial_inverse_depth, params_.initial_inverse_depth_sigma);
}

bool Ekf::add_landmark(const Vec2& pixel, double inverse_depth, double inverse_depth_sigma) {
  if (landmarks_ >= kMaxLandmarks) return false;
  const int n = states(), k = n;
  const Quat q = orientation();
  const Mat3 Ra = rotation_of(q);
  const Vec3 m((pixel.x() - camera_.cx) / camera_.fx, (pixel.y() - camera_.cy) / camera_.fy, 1.0);
  // The new landmark y = (p0, a, b, rho) = (r, m.x, m.y, rho0) and its
  // Jacobians: by the camera's r and q (the ray R(q) m seen in the fixed
  // anchor Ra; nothing else of the state), by the pixel, by the prior.
  Eigen::Matrix<double, kLandmarkStates, 7> Jx = Eigen::Matrix<double, kLandmarkStates, 7>::Zero();
  Jx.block<3, 3>(0, 0) = Mat3::Identity();
  Eigen::Matrix<double, 2, 3> dab_dd;  // at d = m (d.z = 1)
  dab_dd << 1, 0, -m.x(), 0, 1, -m.y();
  Jx.block<2, 4>(3, 3) = dab_dd * (Ra.transpose() * rotate_jacobian(q, m, false));
  const double px2 = params_.pixel_sigma * params_.pixel_sigma;
  const double rho2 = inverse_depth_sigma * inverse_depth_sigma;

  x_.conservativeResize(n + kLandmarkStates);
  x_.segment<3>(k) = position();
  x_(k + 3) = m.x();
  x_(k + 4) = m.y();
  x_(k + 5) = inverse_depth;
  anchor_rotation_[landmarks_] = Ra;

  const Eigen::Matrix<double, kLandmarkStates, Eigen::Dynamic, 0, kLandmarkStates, kMaxStates>
      cross = Jx * covariance().topRows<7>();
  Eigen::Matrix<double, kLandmarkStates, kLandmarkStates> Pyy =
      cross.leftCols<7>() * Jx.transpose();
  Pyy(3, 3) += px2 / (camera_.fx * camera_.fx);
  Pyy(4, 4) += px2 / (camera_.fy * camera_.fy);
  Pyy(5, 5) += rho2;
  offset_[landmarks_] = k;
  size_[landmarks_] = kLandmarkStates;
  ++landmarks_;  // the map now spans the new rows and columns
  states_ += kLandmarkStates;
  CovarianceMap P = P_();
  P.block(k, 0, kLandmarkStates, n) = cross;
  P.block(0, k, n, kLandmarkStates) = cross.transpose();
  P.block<kLandmarkStates, kLandmarkStates>(k, k) = Pyy;
  symmetrise(P);
  return true;
}

void Ekf::remove_states(int first, int count) {
  const int n = states(), tail = n - first - count;
  if (tail > 0) {
    x_.segment(first, tail) = x_.segment(first + count, tail).eval();
    CovarianceMap P = P_();
    for (int r = 0; r < n; ++r)  // columns left, then rows up (no aliasing)
      for (int c = first; c < first + tail; ++c) P(r, c) = P(r, c + count);
    for (int r = first; r < first + tail; ++r)
      for (int c = 0; c < n - count; ++c) P(r, c) = P(r + count, c);
  }
  states_ -= count;
  x_.conservativeResize(states_);
}

void Ekf::remove_landmark(int i) {
  const int k = offset_[i], size = size_[i];
  remove_states(k, size);
  for (int j = i; j + 1 < landmarks_; ++j) {
    anchor_rotation_[j] = anchor_rotation_[j + 1];
    offset_[j] = offset_[j + 1] - size;
    size_[j] = size_[j + 1];
  }
  --landmarks_;
}

double Ekf::linearity_index(int i) const {
  if (is_point(i)) return 0;
  const int k = offset_[i];
  const double rho = x_(k + 5);
  if (!(rho > 0)) return 1e300;
  const Vec3 m = anchor_rotation_[i] * Vec3(x_(k + 3), x_(k + 4), 1.0);
  const Vec3 h = x_.segment<3>(k) + m / rho - position();
  const double d = h.norm();
  const double sigma_rho = std::sqrt(covariance()(k + 5, k + 5));
  const double cos_alpha = m.dot(h) / (m.norm() * d);
  return 4.0 * sigma_rho / (rho * rho) / d * (cos_alpha < 0 ? -cos_alpha : cos_alpha);
}

void Ekf::convert_to_point(int i) {
  if (is_point(i)) return;
  const int k = offset_[i];
  const double rho = x_(k + 5);
  const Mat3& Ra = anchor_rotation_[i];
  const Vec3 m = Ra * Vec3(x_(k + 3), x_(k + 4), 1.0);
  // X = p0 + Ra (a, b, 1) / rho and its Jacobian by (p0, a, b, rho).
  Eigen::Matrix<double, 3, kLandmarkStates> J;
  J.leftCols<3>() = Mat3::Identity();
  J.col(3) = Ra.col(0) / rho;
  J.col(4) = Ra.col(1) / rho;
  J.col(5) = -m / (rho * rho);
  const Vec3 X = x_.segment<3>(k) + m / rho;
  CovarianceMap P = P_();
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxStates> rows = J * P.middleRows<6>(k);
  const Mat3 Pxx = rows.middleCols<6>(k) * J.transpose();
  P.middleRows<3>(k) = rows;
  P.middleCols<3>(k) = rows.transpose();
  P.block<3, 3>(k, k) = Pxx;
  x_.segment<3>(k) = X;
  remove_states(k + 3, kLandmarkStates - 3);
  size_[i] = 3;
  for (int j = i + 1; j < landmarks_; ++j) offset_[j] -= kLandmarkStates - 3;
  symmetrise(P_());
}

bool Ekf::update(const int* landmark, const Vec2* measured, int count) {
  constexpr int kMaxRows = kMaxObservationRows;
  const int n = states(), m = 2 * count;
  if (count <= 0 || m > kMaxRows) return false;
  ObservationModel models[kMaxRows / 2];
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1> innovation(m);
  for (int j = 0; j < count; ++j) {
    if (!observe(landmark[j], &models[j])) return false;
    innovation.segment<2>(2 * j) = measured[j] - models[j].pixel;
  }
  // PHt = P H^T (n x m) from H's non-zero blocks, S = H P H^T + R (m x m).
  CovarianceMap P = P_();
  auto& PHt = PHt_;
  PHt.resize(n, m);
  for (int j = 0; j < count; ++j) {
    const ObservationModel& o = models[j];
    PHt.middleCols<2>(2 * j).noalias() = P.leftCols<7>() * o.camera.transpose();
    PHt.middleCols<2>(2 * j).noalias() +=
        P.middleCols(o.offset, o.size) * o.landmark.leftCols(o.size).transpose();
  }
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows> S(m, m);
  for (int j = 0; j < count; ++j) {
    const ObservationModel& o = models[j];
    S.middleRows<2>(2 * j).noalias() = o.camera * PHt.topRows<7>();
    S.middleRows<2>(2 * j).noalias() +=
        o.landmark.leftCols(o.size) * PHt.middleRows(o.offset, o.size);
  }
  S.diagonal().array() += params_.pixel_sigma * params_.pixel_sigma;
  const Eigen::LLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>>
      llt(S);
  if (llt.info() != Eigen::Success) return false;
  // K = PHt S^-1; x += K innovation; P -= K S K^T = PHt K^T.
  auto& Kt = Kt_;
  Kt.resize(m, n);
  Kt = llt.solve(PHt.transpose());
  x_.noalias() += Kt.transpose() * innovation;
  P.noalias() -= PHt * Kt;
  symmetrise(P);
  normalise_orientation();
  return true;
}

void Ekf::normalise_orientation() {
  const Quat q = orientation();
  const double norm = q.norm();
  const Quat u = q / norm;
  const Mat4 J = (Mat4::Identity() - u * u.transpose()) / norm;
  x_.segment<4>(3) = u;
  CovarianceMap P = P_();
  Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxStates> rows = J * P.middleRows<4>(3);
  P.middleRows<4>(3) = rows;
  Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxStates, 4> cols =
      P.middleCols<4>(3) * J.transpose();
  P.middleCols<4>(3) = cols;
  symmetrise(P);
}

}  // namespace slam
