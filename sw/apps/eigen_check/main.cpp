// C++ on the ISS: fixed-size Eigen (no heap, no exceptions) as the SLAM
// firmware will use it. The SVD of a fixed 3 x 3 matrix (Horn's and
// Umeyama's alignment needs one) and the rotation it gives, printed to 17
// significant digits; tests/integration/test_cpu_eigen.cpp computes the same
// on the host and compares the text. A static object's constructor has run.
#include <Eigen/Dense>
#include <cstdio>

namespace {
// A static object with a constructor: startup runs .init_array before main.
struct Constructed {
  int value;
  Constructed() : value(17) {}
} constructed;
}  // namespace

int main() {
  std::printf("eigen_check: static constructor %s\n",
              constructed.value == 17 ? "ran" : "did not run");
  Eigen::Matrix3d m;
  m << 4, 1, 2, 1, 5, 3, 2, 3, 6;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  const Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  std::printf("eigen_check: singular values %.17g %.17g %.17g\n", s(0), s(1), s(2));
  std::printf("eigen_check: U V^T row 0 %.17g %.17g %.17g\n", r(0, 0), r(0, 1), r(0, 2));
  return 0;
}
