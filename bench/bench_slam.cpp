// The SLAM firmware's estimation code (sw/slam, the host build of the
// firmware's sources). The RGB-D front end: one frame's pose from N
// correspondences, a quarter of them wrong, as RANSAC + Gauss-Newton; and
// the refinement alone (on the ISS: stages.pose_ms). The monocular EKF with
// a full map (20 landmarks, 133 states): the prediction, the update with N
// observations, a landmark's initialisation (on the ISS: the fw slices
// predict, update, init of the slam_ekf scenarios).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "sw/slam/ekf.h"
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

// A filter with a full map of landmarks spread over the image (static: the
// covariance is 141 KB).
slam::Ekf& full_filter() {
  static slam::Ekf f(kCamera, {});
  f.reset(0.5, 0.5);
  for (int i = 0; i < slam::kMaxLandmarks; ++i)
    f.add_landmark(slam::Vec2(40 + 28 * i, 60 + 18 * (i % 20)));
  f.predict(1.0 / 30);
  return f;
}

void BM_EkfPredict(benchmark::State& state) {
  slam::Ekf& f = full_filter();
  for (auto _ : state) {
    f.predict(1.0 / 30);
    benchmark::ClobberMemory();
  }
  state.counters["states"] = f.states();
}
BENCHMARK(BM_EkfPredict)->Unit(benchmark::kMicrosecond);

void BM_EkfUpdate(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  slam::Ekf& f = full_filter();
  static slam::Ekf start = f;
  int which[12];
  slam::Vec2 measured[12];
  for (int j = 0; j < n; ++j) {
    which[j] = j * (slam::kMaxLandmarks / n);  // spread over the map
    f.observe(which[j], &measured[j], nullptr);
    measured[j] += slam::Vec2(0.5, -0.5);
  }
  for (auto _ : state) {
    state.PauseTiming();
    f = start;
    state.ResumeTiming();
    if (!f.update(which, measured, n)) state.SkipWithError("the update was refused");
  }
}
BENCHMARK(BM_EkfUpdate)->Arg(1)->Arg(6)->Arg(12)->Unit(benchmark::kMicrosecond);

}  // namespace
