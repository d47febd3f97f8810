// A filter's covariance as the tests check it: exactly symmetric, no
// negative diagonal, positive semi-definite. The EKF's covariance is
// singular along directions the state cannot move in (the quaternion's
// norm, the world's origin at the start), so the last is a Cholesky by hand
// (the host build of sw/slam forbids Eigen's heap) of P + eps I, eps 1e-12
// of its trace: a negative eigenvalue larger than that fails it.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "sw/slam/ekf.h"

namespace test {

// Empty when healthy, else what is wrong.
inline std::string covariance_problem(const slam::ConstCovarianceMap& P) {
  const auto n = static_cast<size_t>(P.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    if (!(P(i, i) >= 0)) return "negative diagonal at " + std::to_string(i);
    for (Eigen::Index j = 0; j < i; ++j)
      if (P(i, j) != P(j, i))
        return "not symmetric at " + std::to_string(i) + ", " + std::to_string(j);
  }
  const double eps = 1e-12 * P.trace();
  std::vector<double> L(n * n, 0.0);
  for (size_t j = 0; j < n; ++j) {
    double d = P(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) + eps;
    for (size_t k = 0; k < j; ++k) d -= L[j * n + k] * L[j * n + k];
    if (!(d > 0)) return "not positive semi-definite at " + std::to_string(j);
    L[j * n + j] = std::sqrt(d);
    for (size_t i = j + 1; i < n; ++i) {
      double v = P(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      for (size_t k = 0; k < j; ++k) v -= L[i * n + k] * L[j * n + k];
      L[i * n + j] = v / L[j * n + j];
    }
  }
  return {};
}

}  // namespace test
