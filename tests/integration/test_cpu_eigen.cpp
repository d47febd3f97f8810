// C++ firmware with fixed-size Eigen (sw/apps/eigen_check) on the ISS gives
// the host's results bit for bit: the same scalar code (Eigen without its
// packet math, as the firmware is built: EIGEN_DONT_VECTORIZE), the same
// IEEE double arithmetic (the Cortex-A9's VFPv3 has no fused multiply-add,
// nor does the host's baseline x86-64), no libm function involved.
#define EIGEN_DONT_VECTORIZE
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>

#include "tests/support/process.h"

TEST(CpuEigen, TheIssAndTheHostGiveTheSameSvdToTheLastBit) {
  const std::string dir = test::fresh_directory("cpu-eigen");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_hello.yaml", "--set",
       "software.firmware=eigen_check", "--out", dir + "/run"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Eigen::Matrix3d m;
  m << 4, 1, 2, 1, 5, 3, 2, 3, 6;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  const Eigen::Matrix3d u_vt = svd.matrixU() * svd.matrixV().transpose();
  char want[512];
  std::snprintf(want, sizeof want,
                "eigen_check: static constructor ran\n"
                "eigen_check: singular values %.17g %.17g %.17g\n"
                "eigen_check: U V^T row 0 %.17g %.17g %.17g\n",
                s(0), s(1), s(2), u_vt(0, 0), u_vt(0, 1), u_vt(0, 2));
  EXPECT_EQ(test::read_file(dir + "/run/console.log"), want);
}
