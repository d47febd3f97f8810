// Trajectory error against ground truth, as the TUM RGB-D benchmark defines
// it (Sturm et al., IROS 2012): the estimate aligned to the truth by the
// least-squares rigid motion (SE(3): Umeyama's method, Eigen's
// implementation), or with a scale too (Sim(3), for monocular estimates,
// whose scale is unobservable), then the absolute trajectory error (ATE) of the aligned
// positions, the relative pose error over 1 s (RPE, which needs no
// alignment) and the truth's path length. Plain C++ and Eigen: no SystemC.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <vector>

namespace vp {

struct TimedPose {
  double stamp;       // seconds
  Eigen::Matrix3d R;  // camera to world
  Eigen::Vector3d t;
};

struct TrajectoryError {
  size_t poses = 0;
  Eigen::Matrix3d align_R = Eigen::Matrix3d::Identity();  // truth ~ align_R * estimate + align_t
  Eigen::Vector3d align_t = Eigen::Vector3d::Zero();
  bool with_scale = false;
  double scale = 1;  // Sim(3): truth ~ scale * align_R * estimate + align_t
  double ate_rmse = 0, ate_mean = 0, ate_max = 0;  // metres
  size_t rpe_pairs = 0;                            // pose pairs 1 s apart (the closest)
  double rpe_translation_rmse = 0;                 // metres per second
  double rpe_rotation_rmse_deg = 0;                // degrees per second
  double path_length = 0;                          // metres, along the truth
};

// `estimate` and `truth` pair by index (the same frames, in time order);
// at least 3 poses. Throws std::invalid_argument otherwise. `with_scale`:
// Sim(3) alignment; the RPE then measures the estimate at that scale.
TrajectoryError trajectory_error(const std::vector<TimedPose>& estimate,
                                 const std::vector<TimedPose>& truth, double rpe_delta_s = 1.0,
                                 bool with_scale = false);

// ate.json's and metrics' "slam" body.
nlohmann::json to_json(const TrajectoryError& e);

}  // namespace vp
