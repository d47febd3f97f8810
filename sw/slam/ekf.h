// Monocular EKF-SLAM (seed 001), the filter: MonoSLAM's
// constant-velocity camera (position r, orientation quaternion q = (w, x,
// y, z), linear and angular velocity v, w: 13 states) and landmarks in
// inverse depth (6 states each): the anchor p0 (the camera's position when
// the landmark was first seen), the ray's direction as (a, b) on the unit
// plane of a fixed anchor rotation Ra (the camera's orientation then), and
// the inverse depth rho along it:
//     X = p0 + Ra (a, b, 1) / rho.
// Civera's inverse depth uses two angles for the ray; the unit-plane form
// is the same parametrisation without trigonometry (a ray within 90 degrees
// of the anchor's optical axis, which every observed ray is), so the filter
// is + - * / and sqrt only and the ISS and the host agree bit for bit. A
// landmark whose depth is well estimated (Civera's linearity index below a
// threshold) becomes a Euclidean point (3 states, X itself). The
// angular velocity's rotation over dt is the normalised quaternion
// (1, w dt / 2), exact to third order. Fixed-capacity Eigen (no heap): at
// most kMaxLandmarks landmarks.
#pragma once

#include <Eigen/Dense>

#include "geometry.h"

namespace slam {

constexpr int kCameraStates = 13;
constexpr int kLandmarkStates = 6;  // inverse depth; a Euclidean point has 3
constexpr int kMaxLandmarks = 20;
constexpr int kMaxStates = kCameraStates + kLandmarkStates * kMaxLandmarks;

using Quat = Eigen::Vector4d;  // (w, x, y, z)
using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
// The covariance lives in the filter's own storage (kMaxStates^2 doubles,
// 141 KB: static in the firmware, never on a stack), seen through a map.
using CovarianceMap =
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>, 0, Eigen::OuterStride<>>;
using ConstCovarianceMap = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>,
                                      0, Eigen::OuterStride<>>;
constexpr int kMaxObservationRows = 2 * 12;
using ObservationJacobian = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxStates>;

// An observation's model in compact form: the predicted pixel and its
// Jacobian's only non-zero blocks, by the camera's position and orientation
// (states 0..6) and by the landmark's own states (6, or 3 for a point).
struct ObservationModel {
  Vec2 pixel;
  Eigen::Matrix<double, 2, 7> camera;
  Eigen::Matrix<double, 2, kLandmarkStates> landmark;  // the first landmark_states() columns
  int offset = 0, size = 0;                            // the landmark's states in the whole state
};

// The rotation of q by the homogeneous (quadratic) formula: R(q) for unit q.
Mat3 rotation_of(const Quat& q);
Quat quat_product(const Quat& a, const Quat& b);

struct EkfParams {
  double linear_acceleration_sigma = 4.0;    // m/s^2: the velocity's random impulse per second
  double angular_acceleration_sigma = 6.0;   // rad/s^2
  double pixel_sigma = 1.0;                  // an observation's noise, pixels
  double initial_inverse_depth = 0.5;        // 1/m: a new landmark's rho (2 m)
  double initial_inverse_depth_sigma = 0.5;  // 1/m: its 1-sigma (rho 0..1.5 at 2 sigma)
};

class Ekf {
 public:
  Ekf(const Camera& camera, const EkfParams& params);

  // The camera at the world's origin, looking along +z, at rest; its
  // uncertainty (position, orientation exact: the world is the first frame;
  // velocities with the given sigmas).
  void reset(double velocity_sigma, double angular_velocity_sigma);

  // The constant-velocity prediction over dt seconds.
  void predict(double dt);

  int landmarks() const { return landmarks_; }
  int states() const { return states_; }
  // Landmark i's first state and its state count (6: inverse depth, 3: point).
  int landmark_offset(int landmark) const { return offset_[landmark]; }
  int landmark_states(int landmark) const { return size_[landmark]; }
  bool is_point(int landmark) const { return size_[landmark] == 3; }
  const StateVector& state() const { return x_; }
  // The state as it is (tests; the size must be states()).
  void set_state(const StateVector& x) { x_ = x; }
  void set_covariance(const Eigen::Ref<const Eigen::MatrixXd>& P) { P_() = P; }
  ConstCovarianceMap covariance() const {
    return ConstCovarianceMap(P_data_, states(), states(), Eigen::OuterStride<>(kMaxStates));
  }
  Vec3 position() const { return x_.segment<3>(0); }
  Quat orientation() const { return x_.segment<4>(3); }
  // Camera to world.
  Rigid pose() const;

  // Landmark i's predicted pixel and its Jacobian by the whole state (2 x
  // states()); false when the landmark is behind the camera.
  bool observe(int landmark, Vec2* pixel, ObservationJacobian* H) const;
  bool observe(int landmark, ObservationModel* model) const;
  // Its predicted pixel and innovation covariance S = H P H^T + R; false
  // when behind the camera.
  bool innovation(int landmark, Vec2* pixel, Mat2* S) const;
  // Landmark i's world point (X = p0 + Ra (a, b, 1) / rho; rho <= 0: far).
  Vec3 landmark_point(int landmark) const;
  double landmark_inverse_depth(int landmark) const;  // a point's: 1 / its distance to the camera

  // Civera's linearity index of an inverse-depth landmark seen from the
  // camera now: 4 sigma_d / d |cos alpha| (d the distance, sigma_d =
  // sigma_rho / rho^2, alpha between the anchor's ray and today's); small:
  // the Euclidean point is as linear as the inverse depth. Infinite for a
  // landmark with rho <= 0 (and 0 for a point).
  double linearity_index(int landmark) const;
  // The inverse-depth landmark as a Euclidean point, its covariance through
  // the conversion's Jacobian.
  void convert_to_point(int landmark);

  // A landmark from the pixel it is first seen at; false when the map is
  // full. Its covariance from the camera's (through the anchor) and from the
  // pixel noise and the inverse depth prior.
  bool add_landmark(const Vec2& pixel);
  // ...at a known inverse depth (MonoSLAM's known target: the rule that
  // fixes the monocular scale in the first frame).
  bool add_landmark(const Vec2& pixel, double inverse_depth, double inverse_depth_sigma);
  void remove_landmark(int landmark);

  // The EKF update with `count` observations: landmark indices and measured
  // pixels. P -= K S K^T, symmetrised; q renormalised (its covariance
  // through the normalisation's Jacobian). False (nothing changed) when S is
  // not positive definite.
  bool update(const int* landmark, const Vec2* measured, int count);

 private:
  void normalise_orientation();
  // Deletes `count` states from `first` on (rows and columns of P).
  void remove_states(int first, int count);

  Camera camera_;
  EkfParams params_;
  CovarianceMap P_() {
    return CovarianceMap(P_data_, states(), states(), Eigen::OuterStride<>(kMaxStates));
  }
  StateVector x_;
  double P_data_[kMaxStates * kMaxStates];
  // The update's working matrices (25 KB each: members, not on the stack).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxObservationRows, kMaxStates> Kt_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxObservationRows> PHt_;
  int landmarks_ = 0, states_ = kCameraStates;
  int offset_[kMaxLandmarks] = {}, size_[kMaxLandmarks] = {};
  Mat3 anchor_rotation_[kMaxLandmarks];
};

}  // namespace slam
