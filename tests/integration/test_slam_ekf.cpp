// Monocular EKF-SLAM on the ISS end to end (scenarios/slam_ekf_*.yaml, the
// slam_ekf app): with the correlator and with the CPU's search the 300-frame
// circle is tracked within 2 % of its path (Sim(3)-aligned; ate.json
// checked against this test's own alignment) and the two trajectories are
// the same bytes; the host build of sw/slam, fed the run's corners and
// correlations, computes the ISS's trajectory to the last bit, and its
// covariance stays symmetric positive semi-definite over all 300 frames.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <future>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "sw/slam/mono_slam.h"
#include "tests/support/covariance.h"
#include "tests/support/csv.h"
#include "tests/support/process.h"
#include "tests/support/scenario_run.h"
#include "tests/support/tum.h"
#include "vp/camera/geometry.h"
#include "vp/scenario/scenario.h"

namespace {

using test::json_file;
using test::run_scenario;
using test::RunResult;
using test::scenario_file;

using test::read_tum;
using test::TumPose;

// The Sim(3) least-squares alignment of the estimate onto the truth, by
// this test's own route: the rotation from the SVD of the cross-covariance
// (Kabsch, reflection corrected), then the scale that minimises the squared
// error for that rotation, sum (g_i . R e_i) / sum |e_i|^2 over the centred
// points, and the ATE RMSE.
double sim3_ate_rmse(const std::vector<Eigen::Vector3d>& e, const std::vector<Eigen::Vector3d>& g,
                     double* scale) {
  Eigen::Vector3d ce = Eigen::Vector3d::Zero(), cg = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < e.size(); ++i) {
    ce += e[i];
    cg += g[i];
  }
  ce /= static_cast<double>(e.size());
  cg /= static_cast<double>(g.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < e.size(); ++i) C += (g[i] - cg) * (e[i] - ce).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  double num = 0, den = 0;
  for (size_t i = 0; i < e.size(); ++i) {
    num += (g[i] - cg).dot(R * (e[i] - ce));
    den += (e[i] - ce).squaredNorm();
  }
  *scale = num / den;
  double sum2 = 0;
  for (size_t i = 0; i < e.size(); ++i)
    sum2 += (g[i] - (cg + *scale * R * (e[i] - ce))).squaredNorm();
  return std::sqrt(sum2 / static_cast<double>(e.size()));
}

void expect_a_good_run(const RunResult& r) {
  ASSERT_EQ(r.result.exit_code, 0) << r.result.err;
  const nlohmann::json ate = json_file(r.dir + "/ate.json");
  EXPECT_EQ(ate["frames"], 300);
  EXPECT_EQ(ate["with_ground_truth"], 300);
  EXPECT_EQ(ate["alignment"]["method"], "Sim(3) least squares (Umeyama, with scale)");
  const double path = ate["path_length_m"];
  const double rmse = ate["ate_m"]["rmse"];
  EXPECT_GT(path, 2.9);  // 0.3 m/s for 10 s
  EXPECT_LE(rmse, 0.02 * path);
  // This test's own alignment of the written files.
  const std::vector<TumPose> estimate = read_tum(r.dir + "/trajectory.tum");
  std::map<std::string, Eigen::Vector3d> truth;
  for (const TumPose& p : read_tum(r.dir + "/groundtruth.tum")) truth[p.stamp] = p.t;
  std::vector<Eigen::Vector3d> e, g;
  for (const TumPose& p : estimate) {
    ASSERT_TRUE(truth.count(p.stamp)) << p.stamp;
    e.push_back(p.t);
    g.push_back(truth[p.stamp]);
  }
  double scale = 0;
  EXPECT_NEAR(sim3_ate_rmse(e, g, &scale), rmse, 1e-6);
  EXPECT_NEAR(scale, ate["alignment"]["scale"].get<double>(), 1e-6);
  // Every frame processed, in order.
  const test::CsvTable frames(test::read_file(r.dir + "/frames.csv"));
  ASSERT_EQ(frames.rows(), 300u);
  for (size_t i = 0; i < frames.rows(); ++i) EXPECT_EQ(frames.cell(i, "processed"), "1") << i;
}

std::vector<uint8_t> bytes_of_hex(const std::string& hex) {
  std::vector<uint8_t> out;
  for (size_t i = 0; i + 1 < hex.size(); i += 2)
    out.push_back(static_cast<uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  return out;
}

// The host build of sw/slam, given the run's corner lists (features/, in
// the IP's order) and each frame's correlations (correlations.csv, slot =
// landmark), makes the app's calls in the app's order and prints the same
// trajectory to all 17 digits; its covariance is checked every frame.
void expect_the_host_to_replay_the_iss(const RunResult& hw) {
  ASSERT_EQ(hw.result.exit_code, 0) << hw.result.err;
  const vp::Scenario scenario = vp::config::load_scenario(scenario_file("slam_ekf_hw_corr"));
  const vp::SoftwareConfig::Slam& c = scenario.software.slam;
  slam::MonoSlamParams p;
  p.max_landmarks = static_cast<int>(c.max_landmarks);
  p.max_updates = static_cast<int>(c.max_updates);
  p.max_window_half = static_cast<int>(c.max_window);
  p.max_distance = static_cast<unsigned>(c.max_distance);
  p.max_misses = static_cast<int>(c.max_misses);
  p.min_separation = static_cast<int>(c.min_separation);
  p.search_sigma = c.search_sigma;
  p.known_depth = c.known_depth_m;
  p.known_depth_sigma = c.known_depth_sigma_m;
  p.inverse_depth_sigma = c.inverse_depth_sigma;
  p.linearity_threshold = c.linearity_threshold;
  p.filter.linear_acceleration_sigma = c.acceleration_sigma;
  p.filter.angular_acceleration_sigma = c.angular_acceleration_sigma;
  p.filter.pixel_sigma = c.pixel_sigma;
  const vp::PinholeIntrinsics k = vp::PinholeIntrinsics::from_fov(640, 480, 60);
  auto filter = std::make_unique<slam::MonoSlam>(slam::Camera{k.fx, k.fy, k.cx, k.cy}, 640, 480, p);
  const double period = 1000.0 / 30000;  // the camera's rate as sim control gives it (mHz)

  std::map<uint32_t, std::map<int, slam::Correlation>> correlations;
  {
    const test::CsvTable t(test::read_file(hw.dir + "/correlations.csv"));
    for (size_t i = 0; i < t.rows(); ++i)
      correlations[static_cast<uint32_t>(std::stoul(t.cell(i, "frame")))][std::stoi(
          t.cell(i, "slot"))] = {t.cell(i, "valid") == "1",
                                 static_cast<unsigned>(std::stoul(t.cell(i, "distance"))),
                                 std::stoi(t.cell(i, "x")), std::stoi(t.cell(i, "y"))};
  }
  const std::vector<TumPose> iss = read_tum(hw.dir + "/trajectory.tum");
  ASSERT_EQ(iss.size(), 300u);
  int unhealthy = 0, points = 0;
  for (uint32_t frame = 0; frame < 300; ++frame) {
    std::vector<slam::Correlation> results(static_cast<size_t>(slam::kMaxLandmarks));
    ASSERT_EQ(correlations[frame].size(), static_cast<size_t>(filter->landmarks())) << frame;
    for (const auto& [slot, r] : correlations[frame]) results.at(static_cast<size_t>(slot)) = r;
    filter->correct(results.data(), nullptr);
    char name[64];
    std::snprintf(name, sizeof name, "/features/frame_%06u.csv", frame);
    const test::CsvTable f(test::read_file(hw.dir + name));
    std::vector<std::vector<uint8_t>> descriptors;
    std::vector<slam::Corner> corners;
    for (size_t i = 0; i < f.rows(); ++i) {
      descriptors.push_back(bytes_of_hex(f.cell(i, "descriptor")));
      corners.push_back({std::stoi(f.cell(i, "x")), std::stoi(f.cell(i, "y")),
                         static_cast<unsigned>(std::stoul(f.cell(i, "score"))), nullptr});
    }
    for (size_t i = 0; i < corners.size(); ++i) corners[i].descriptor = descriptors[i].data();
    filter->add_landmarks(corners.data(), static_cast<int>(corners.size()));
    const std::string why = test::covariance_problem(filter->filter().covariance());
    if (!why.empty()) {
      ++unhealthy;
      ADD_FAILURE() << "frame " << frame << ": " << why;
    }
    for (int i = 0; i < filter->landmarks(); ++i) points += filter->filter().is_point(i) ? 1 : 0;
    // The pose as the platform writes it.
    const slam::Rigid pose = filter->pose();
    cv::Matx33d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = pose.R(i, j);
    const cv::Vec4d q = vp::quaternion_of(R);
    char line[320];
    std::snprintf(line, sizeof line, " %.17g %.17g %.17g %.17g %.17g %.17g %.17g", pose.t.x(),
                  pose.t.y(), pose.t.z(), q[0], q[1], q[2], q[3]);
    ASSERT_EQ(std::string(line), iss[frame].text) << "frame " << frame;
    filter->predict(period);
    filter->search_windows();
  }
  EXPECT_EQ(unhealthy, 0);
  std::printf("replayed 300 frames; %d landmark-frames as Euclidean points\n", points);
}

// The two 300-frame runs (the correlator's with its corner lists dumped for
// the replay), side by side.
TEST(SlamEkf300Frames, BothCorrelationsFollowTheCircleAlikeAndTheHostReplaysTheIss) {
  auto hw_run = std::async(std::launch::async, [] {
    return run_scenario(scenario_file("slam_ekf_hw_corr"), "slam_ekf_hw",
                        {"run.dump_features=true"});
  });
  auto sw_run = std::async(std::launch::async, [] {
    return run_scenario(scenario_file("slam_ekf_sw_corr"), "slam_ekf_sw");
  });
  const RunResult hw = hw_run.get(), sw = sw_run.get();
  {
    SCOPED_TRACE("slam_ekf_hw_corr");
    expect_a_good_run(hw);
  }
  {
    SCOPED_TRACE("slam_ekf_sw_corr");
    expect_a_good_run(sw);
  }
  EXPECT_EQ(test::read_file(sw.dir + "/trajectory.tum"),
            test::read_file(hw.dir + "/trajectory.tum"));
  // The same matches, found by the IP or by the CPU.
  EXPECT_EQ(test::read_file(sw.dir + "/tracks.csv"), test::read_file(hw.dir + "/tracks.csv"));
  SCOPED_TRACE("the host's replay of slam_ekf_hw_corr");
  expect_the_host_to_replay_the_iss(hw);
}

}  // namespace

// slam_ekf_contention at three loads (the two generators nearly idle, then
// 1.3 GB/s, then 3.3 GB/s offered): the CPU's cache-line fills, the DMA's
// corner lists and the VDMA's frames wait longer at the DDR, step by step,
// and the frames' latency does not shrink; the estimate does not change (the
// load moves times, not results, while no frame is skipped).
TEST(SlamEkfContention, TheLoadStretchesTheBusAndLeavesTheTrajectory) {
  const std::vector<std::pair<int, int>> loads{{1, 1}, {1000, 300}, {2500, 800}};
  std::vector<std::future<RunResult>> runs;
  for (const auto& [hp1, gp0] : loads) {
    runs.push_back(std::async(std::launch::async, [hp1 = hp1, gp0 = gp0] {
      return run_scenario(scenario_file("slam_ekf_contention"),
                          "slam_ekf_contention_" + std::to_string(hp1),
                          {"run.frames=5", "traffic.0.bandwidth_MBps=" + std::to_string(hp1),
                           "traffic.1.bandwidth_MBps=" + std::to_string(gp0)});
    }));
  }
  std::vector<RunResult> done;
  for (auto& f : runs) done.push_back(f.get());
  double cpu = 0, dma = 0, vdma = 0, latency = 0, ddr = 0;
  for (size_t i = 0; i < done.size(); ++i) {
    SCOPED_TRACE(loads[i].first);
    ASSERT_EQ(done[i].result.exit_code, 0) << done[i].result.err;
    const nlohmann::json m = json_file(done[i].dir + "/metrics.json");
    const nlohmann::json& masters = m["bus"]["masters"];
    const double c = masters["cpu"]["latency_ns"]["mean"], d = masters["dma"]["latency_ns"]["mean"],
                 v = masters["vdma"]["latency_ns"]["mean"], l = m["frames"]["latency_ms"]["mean"],
                 u = m["ddr"]["utilization"];
    EXPECT_GT(c, cpu);
    EXPECT_GT(d, dma);
    EXPECT_GT(v, vdma);
    EXPECT_GE(l, latency);
    EXPECT_GT(u, ddr);
    cpu = c, dma = d, vdma = v, latency = l, ddr = u;
    EXPECT_EQ(test::read_file(done[i].dir + "/trajectory.tum"),
              test::read_file(done[0].dir + "/trajectory.tum"));
    const test::CsvTable frames(test::read_file(done[i].dir + "/frames.csv"));
    ASSERT_EQ(frames.rows(), 5u);
    for (size_t f = 0; f < frames.rows(); ++f) EXPECT_EQ(frames.cell(f, "processed"), "1");
  }
  EXPECT_GT(ddr, 0.4);  // the last load keeps the DDR busy
}

// slam_ekf_paper: frames from memory through the VDMA's read channel at the
// 80 MHz PL clock. Each frame streams in (479 x 800 + 640) clocks of 12.5 ns
// = 4,798,000 ns from its first pixel, on a PL clock edge, at least a frame
// period (525 x 800 clocks, 5.25 ms) after the previous one and only after
// the firmware has the previous frame's corners; the correlator and the CPU
// find the same matches, so the trajectories are the same bytes, and the
// correlator's frames come faster (the rate is the system's: the stream plus
// the CPU's phases, no camera period).
TEST(SlamEkfPaper, FramesFromMemoryStreamAtThePlClockAndBothCorrelationsAgree) {
  auto run = [](const std::string& correlate) {
    return std::async(std::launch::async, [correlate] {
      return run_scenario(scenario_file("slam_ekf_paper"), "slam_ekf_paper_" + correlate,
                          {"run.frames=30", "software.mapping.correlate=" + correlate});
    });
  };
  // The stream's timing from the scenario's parameters: the PL clock and the
  // video geometry (slam_ekf_paper.yaml's camera section).
  const vp::Scenario paper = vp::config::load_scenario(scenario_file("slam_ekf_paper"));
  const double clock_ns = 1e9 / static_cast<double>(paper.camera.pclk_hz.hz);
  const double stream_ns =
      static_cast<double>((paper.camera.height - 1) * paper.camera.h_total + paper.camera.width) *
      clock_ns;
  const double frame_period_ns =
      static_cast<double>(paper.camera.h_total * paper.camera.v_total) * clock_ns;
  auto sw_run = run("sw"), hw_run = run("hw");
  const RunResult sw = sw_run.get(), hw = hw_run.get();
  double fps[2] = {0, 0};
  for (const RunResult* r : {&sw, &hw}) {
    SCOPED_TRACE(r->dir);
    ASSERT_EQ(r->result.exit_code, 0) << r->result.err;
    const test::CsvTable frames(test::read_file(r->dir + "/frames.csv"));
    ASSERT_EQ(frames.rows(), 30u);
    double previous_start = -1e18;
    for (size_t i = 0; i < frames.rows(); ++i) {
      SCOPED_TRACE(i);
      EXPECT_EQ(frames.cell(i, "frame"), std::to_string(i));
      EXPECT_EQ(frames.cell(i, "processed"), "1");
      const double start = std::stod(frames.cell(i, "t_start_ns"));
      const double end = std::stod(frames.cell(i, "t_end_ns"));
      EXPECT_NEAR(end - start, stream_ns, 1e-3);  // 4,798,000 ns
      EXPECT_NEAR(std::fmod(start, clock_ns), 0.0, 1e-3);
      EXPECT_GE(start - previous_start, frame_period_ns - 1e-3);  // 5.25 ms
      if (i > 0) {
        EXPECT_GT(start, std::stod(frames.cell(i - 1, "t_features_ns")));
      }
      previous_start = start;
    }
    const nlohmann::json m = json_file(r->dir + "/metrics.json");
    EXPECT_EQ(m["vdma"]["mm2s_frames"], 30);
    EXPECT_EQ(m["vdma"]["dropped_lines"], 0);
    fps[r == &hw] = m["frames"]["fps"];
    const nlohmann::json ate = json_file(r->dir + "/ate.json");
    EXPECT_EQ(ate["with_ground_truth"], 30);
    EXPECT_LE(ate["ate_m"]["rmse"].get<double>(), 0.02 * ate["path_length_m"].get<double>());
  }
  EXPECT_EQ(test::read_file(sw.dir + "/trajectory.tum"),
            test::read_file(hw.dir + "/trajectory.tum"));
  EXPECT_EQ(test::read_file(sw.dir + "/tracks.csv"), test::read_file(hw.dir + "/tracks.csv"));
  EXPECT_GT(fps[1], fps[0]);
}
