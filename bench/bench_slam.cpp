// The front end's pose code (sw/slam, the host build of the firmware's
// sources): one frame's pose from N correspondences, a quarter of them
// wrong, as RANSAC + Gauss-Newton; and the refinement alone. The ISS runs
// the same code: its time there is the scenarios' stages.pose_ms.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "sw/slam/pose.h"

namespace {

const slam::Camera kCamera{554.3, 554.3, 319.5, 239.5};

std::vector<slam::Correspondence> correspondences(unsigned n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 639), v(0, 479), z(1.0, 4.0), noise(-0.5, 0.5);
  slam::Rigid motion;
  motion.R = Eigen::AngleAxisd(0.017, slam::Vec3::UnitY()).toRotationMatrix();
  motion.t = slam::Vec3(0.016, 0, 0.001);
  std::vector<slam::Correspondence> c;
  for (unsigned i = 0; i < n; ++i) {
    const slam::Vec3 p = kCamera.back_project(u(rng), v(rng), z(rng));
    const slam::Vec3 q = motion.apply(p);
    slam::Vec2 px = kCamera.project(q) + slam::Vec2(noise(rng), noise(rng));
    if (i % 4 == 0) px += slam::Vec2(60, -40);  // a wrong match
    c.push_back({p, px, kCamera.back_project(px.x(), px.y(), q.z()), true});
  }
  return c;
}

void BM_EstimatePose(benchmark::State& state) {
  const auto n = static_cast<unsigned>(state.range(0));
  const auto c = correspondences(n);
  std::vector<uint8_t> inlier(n);
  std::vector<uint16_t> scratch(n);
  slam::PoseEstimate e;
  for (auto _ : state) {
    e = slam::estimate_pose(c.data(), n, kCamera, {}, 7, inlier.data(), scratch.data());
    benchmark::DoNotOptimize(e);
  }
  state.counters["inliers"] = e.inliers;
  state.counters["hypotheses"] = e.hypotheses;
}
BENCHMARK(BM_EstimatePose)->Arg(200)->Arg(800)->Arg(2000)->Unit(benchmark::kMicrosecond);

void BM_RefinePose(benchmark::State& state) {
  const auto n = static_cast<unsigned>(state.range(0));
  const auto c = correspondences(n);
  std::vector<uint8_t> use(n);
  for (unsigned i = 0; i < n; ++i) use[i] = i % 4 != 0;
  for (auto _ : state) {
    const slam::Rigid r = slam::refine_pose(c.data(), n, use.data(), kCamera, {}, 5);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_RefinePose)->Arg(800)->Unit(benchmark::kMicrosecond);

}  // namespace
