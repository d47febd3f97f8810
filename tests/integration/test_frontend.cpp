// The RGB-D front end end to end (scenarios/frontend_*.yaml, the frontend app
// on the ISS): every mapping of extraction and matching to IP or CPU tracks
// the synthetic truth and gives the same trajectory; ate.json agrees with
// this test's own alignment (Horn's quaternion method, not the platform's
// Umeyama); the host, given the run's keypoints, matches and depth, computes
// the ISS's poses to the last bit; a TUM RGB-D layout written from the
// renderer is read and tracked as well; a frame without depth or keypoints
// is flagged and its pose held.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "ip/hoofr_extract/config.h"
#include "sw/slam/tracker.h"
#include "tests/support/csv.h"
#include "tests/support/process.h"
#include "tests/support/scenario_run.h"
#include "tests/support/tum.h"
#include "vp/camera/geometry.h"
#include "vp/camera/synthetic_scene.h"
#include "vp/scenario/scenario.h"

namespace fs = std::filesystem;

namespace {

using test::json_file;
using test::run_scenario;
using test::RunResult;
using test::scenario_file;

using test::read_tum;
using test::TumPose;

// Horn's closed form (J. Opt. Soc. Am. A 4(4), 1987): the rotation taking
// the centred `from` points onto the centred `to` points is the unit
// quaternion of the largest eigenvalue of the 4 x 4 matrix N built from
// their cross-covariance.
struct Alignment {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
};
Alignment horn(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  Eigen::Vector3d cf = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < from.size(); ++i) {
    cf += from[i];
    ct += to[i];
  }
  cf /= static_cast<double>(from.size());
  ct /= static_cast<double>(to.size());
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();  // S(a, b) = sum of from_a to_b
  for (size_t i = 0; i < from.size(); ++i) S += (from[i] - cf) * (to[i] - ct).transpose();
  const double xx = S(0, 0), xy = S(0, 1), xz = S(0, 2), yx = S(1, 0), yy = S(1, 1), yz = S(1, 2),
               zx = S(2, 0), zy = S(2, 1), zz = S(2, 2);
  Eigen::Matrix4d N;
  N << xx + yy + zz, yz - zy, zx - xz, xy - yx,  //
      yz - zy, xx - yy - zz, xy + yx, zx + xz,   //
      zx - xz, xy + yx, -xx + yy - zz, yz + zy,  //
      xy - yx, zx + xz, yz + zy, -xx - yy + zz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(N);
  const Eigen::Vector4d v = eigen.eigenvectors().col(3);  // ascending order: the largest last
  const Eigen::Quaterniond q(v(0), v(1), v(2), v(3));
  Alignment a;
  a.R = q.normalized().toRotationMatrix();
  a.t = ct - a.R * cf;
  return a;
}

// ate.json against this test's own figures, from the written files: the
// estimate's stamps looked up in the truth (the same text), Horn's
// alignment, ATE, RPE over 1 s, the truth's path length.
void expect_ate_json_is_right(const std::string& dir) {
  const std::vector<TumPose> estimate = read_tum(dir + "/trajectory.tum");
  std::map<std::string, TumPose> truth;
  for (const TumPose& p : read_tum(dir + "/groundtruth.tum")) truth[p.stamp] = p;
  std::vector<Eigen::Vector3d> from, to;
  std::vector<const TumPose*> e, g;
  for (const TumPose& p : estimate) {
    const auto it = truth.find(p.stamp);
    if (it == truth.end()) continue;
    from.push_back(p.t);
    to.push_back(it->second.t);
    e.push_back(&p);
    g.push_back(&it->second);
  }
  const nlohmann::json ate = json_file(dir + "/ate.json");
  ASSERT_EQ(ate["with_ground_truth"].get<size_t>(), from.size());
  ASSERT_GE(from.size(), 3u);
  const Alignment a = horn(from, to);
  double sum2 = 0, sum = 0, max = 0, path = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    const double d = (a.R * from[i] + a.t - to[i]).norm();
    sum2 += d * d;
    sum += d;
    max = std::max(max, d);
    if (i) path += (to[i] - to[i - 1]).norm();
  }
  const double n = static_cast<double>(from.size());
  EXPECT_NEAR(ate["ate_m"]["rmse"].get<double>(), std::sqrt(sum2 / n), 1e-6);
  EXPECT_NEAR(ate["ate_m"]["mean"].get<double>(), sum / n, 1e-6);
  EXPECT_NEAR(ate["ate_m"]["max"].get<double>(), max, 1e-6);
  EXPECT_NEAR(ate["path_length_m"].get<double>(), path, 1e-6);
  // RPE: each pose against the one closest to 1 s later (TUM's
  // evaluate_rpe with delta 1 s), within half a frame interval of it.
  std::vector<double> stamps;
  for (const TumPose* p : g) stamps.push_back(std::stod(p->stamp));
  double min_gap = 1e9;
  for (size_t i = 1; i < stamps.size(); ++i) min_gap = std::min(min_gap, stamps[i] - stamps[i - 1]);
  double t2 = 0, r2 = 0;
  size_t pairs = 0;
  for (size_t i = 0; i < e.size(); ++i) {
    size_t j = i;
    for (size_t k = i + 1; k < e.size(); ++k)
      if (std::abs(stamps[k] - stamps[i] - 1.0) < std::abs(stamps[j] - stamps[i] - 1.0)) j = k;
    if (j == i || std::abs(stamps[j] - stamps[i] - 1.0) > min_gap / 2) continue;
    const Eigen::Quaterniond dq = g[i]->q.conjugate() * g[j]->q;
    const Eigen::Vector3d tq = g[i]->q.conjugate() * (g[j]->t - g[i]->t);
    const Eigen::Quaterniond dp = e[i]->q.conjugate() * e[j]->q;
    const Eigen::Vector3d tp = e[i]->q.conjugate() * (e[j]->t - e[i]->t);
    t2 += (dq.conjugate() * (tp - tq)).squaredNorm();
    const double angle = Eigen::AngleAxisd(dq.conjugate() * dp).angle() * 180 / M_PI;
    r2 += angle * angle;
    ++pairs;
  }
  if (pairs) {
    EXPECT_EQ(ate["rpe_per_s"]["pairs"].get<size_t>(), pairs);
    EXPECT_NEAR(ate["rpe_per_s"]["translation_rmse_m"].get<double>(),
                std::sqrt(t2 / static_cast<double>(pairs)), 1e-6);
    EXPECT_NEAR(ate["rpe_per_s"]["rotation_rmse_deg"].get<double>(),
                std::sqrt(r2 / static_cast<double>(pairs)), 1e-6);
  } else {
    EXPECT_TRUE(ate["rpe_per_s"].is_null());
  }
}

// What every front-end run promises: 60 frames or more, a pose for each,
// none lost, the trajectory within 1 % of the path (in ATE RMSE), the
// stages in order in frames.csv, and the figures in metrics.json.
void expect_a_good_run(const RunResult& r, uint64_t min_frames = 60) {
  ASSERT_EQ(r.result.exit_code, 0) << r.result.err;
  const nlohmann::json m = json_file(r.dir + "/metrics.json");
  EXPECT_GE(m["frames"]["count"].get<uint64_t>(), min_frames);
  const nlohmann::json slam = m["slam"];
  EXPECT_EQ(slam, json_file(r.dir + "/ate.json"));
  EXPECT_EQ(slam["tracking_lost"].get<uint64_t>(), 0u);
  EXPECT_GE(slam["poses"].get<uint64_t>(), min_frames);
  EXPECT_LE(slam["ate_m"]["rmse"].get<double>(), 0.01 * slam["path_length_m"].get<double>());
  EXPECT_GT(slam["path_length_m"].get<double>(), 0.5);
  for (const char* key : {"fps"}) EXPECT_TRUE(m["frames"][key].is_number()) << key;
  EXPECT_TRUE(m["frames"]["latency_ms"]["mean"].is_number());
  EXPECT_TRUE(m["frames"]["period_ms"]["mean"].is_number());
  for (const char* stage : {"extract_ms", "match_ms", "pose_ms"})
    EXPECT_GT(m["stages"][stage]["count"].get<uint64_t>(), 0u) << stage;
  expect_ate_json_is_right(r.dir);
  const test::CsvTable frames(test::read_file(r.dir + "/frames.csv"));
  size_t processed = 0;
  for (size_t i = 0; i < frames.rows(); ++i) {
    if (frames.cell(i, "processed") != "1") continue;
    const double start = std::stod(frames.cell(i, "t_start_ns"));
    const double extract = std::stod(frames.cell(i, "t_extract_ns"));
    const double pose = std::stod(frames.cell(i, "t_pose_ns"));
    EXPECT_LT(start, extract) << i;
    EXPECT_LT(extract, pose) << i;
    if (processed++ > 0) {
      const double match = std::stod(frames.cell(i, "t_match_ns"));
      EXPECT_LT(extract, match) << i;
      EXPECT_LT(match, pose) << i;
    } else {
      EXPECT_EQ(frames.cell(i, "t_match_ns"), "");  // nothing to match the first frame with
    }
    EXPECT_EQ(frames.cell(i, "tracking_lost"), "0") << i;
  }
  EXPECT_GE(processed, min_frames);
}

TEST(FrontendAtVga, EveryMappingTracksTheTruthAndAllGiveTheSameTrajectory) {
  const std::vector<std::string> names{"frontend_rgbd_hw", "frontend_rgbd_sw", "frontend_mapping",
                                       "frontend_mapping_reverse"};
  std::vector<std::future<RunResult>> runs;
  for (const std::string& name : names)
    runs.push_back(std::async(std::launch::async, [name] {
      return run_scenario(scenario_file(name), "frontend_vga_" + name);
    }));
  std::vector<RunResult> done;
  for (auto& f : runs) done.push_back(f.get());
  for (size_t i = 0; i < done.size(); ++i) {
    SCOPED_TRACE(names[i]);
    expect_a_good_run(done[i]);
  }
  // Bit-identical keypoints and matches on every path: bit-identical poses.
  const std::string hw = test::read_file(done[0].dir + "/trajectory.tum");
  for (size_t i = 1; i < done.size(); ++i)
    EXPECT_EQ(test::read_file(done[i].dir + "/trajectory.tum"), hw) << names[i];
}

TEST(FrontendAt720p, BothIpsTrackTheTruth) {
  expect_a_good_run(run_scenario(scenario_file("frontend_rgbd_720p"), "frontend_720p"));
}

// The host build of sw/slam, given what the run dumped (hoofr/ keypoints in
// list order, matches.csv with the accepted flags, the depth images the
// camera streamed), computes the ISS's poses: the same text to all 17
// digits. Everything the pose code computes is +, -, *, / and sqrt, which
// are IEEE-exact on both.
TEST(FrontendCoverification, TheHostComputesTheIssPosesToTheLastBit) {
  const RunResult r = run_scenario(
      scenario_file("frontend_rgbd_hw"), "frontend_coverification",
      {"run.frames=20", "run.dump_features=true", "run.dump_matches=true", "run.dump_depth=true"});
  ASSERT_EQ(r.result.exit_code, 0) << r.result.err;
  const vp::PinholeIntrinsics k = vp::PinholeIntrinsics::from_fov(640, 480, 60);
  // The scenario's software.frontend and ips.hoofr_extract (frontend_rgbd_hw
  // leaves them at their defaults), as the platform hands them to the firmware.
  const vp::SoftwareConfig::Frontend f;
  const vp::HoofrExtractConfig grid;
  slam::TrackerParams params;
  params.pose.hypotheses = static_cast<unsigned>(f.hypotheses);
  params.pose.confidence = f.ransac_confidence;
  params.pose.inlier_pixels = f.inlier_pixels;
  params.pose.min_inliers = static_cast<unsigned>(f.min_inliers);
  params.pose.min_inlier_ratio = f.min_inlier_ratio;
  params.keyframe_translation = f.keyframe_translation_m;
  params.keyframe_rotation_cos = std::cos(f.keyframe_rotation_deg * M_PI / 180.0);
  params.keyframe_inlier_ratio = f.keyframe_inlier_ratio;
  params.max_flow_pixels =
      f.keyframe_flow_cells *
      std::min(double(640 - 2 * grid.border) / static_cast<double>(grid.cells_x),
               double(480 - 2 * grid.border) / static_cast<double>(grid.cells_y));
  auto tracker = std::make_unique<slam::Tracker>(slam::Camera{k.fx, k.fy, k.cx, k.cy}, params);

  std::map<uint32_t, std::map<uint16_t, uint16_t>> accepted;  // frame -> query -> best
  std::map<uint32_t, size_t> queries;
  {
    const test::CsvTable m(test::read_file(r.dir + "/matches.csv"));
    for (size_t i = 0; i < m.rows(); ++i) {
      const auto frame = static_cast<uint32_t>(std::stoul(m.cell(i, "frame")));
      ++queries[frame];
      if (m.cell(i, "accepted") == "1")
        accepted[frame][static_cast<uint16_t>(std::stoul(m.cell(i, "query")))] =
            static_cast<uint16_t>(std::stoul(m.cell(i, "best")));
    }
  }
  const std::vector<TumPose> iss = read_tum(r.dir + "/trajectory.tum");
  ASSERT_EQ(iss.size(), 20u);
  for (uint32_t frame = 0; frame < 20; ++frame) {
    char name[64];
    std::snprintf(name, sizeof name, "/hoofr/frame_%06u.csv", frame);
    const test::CsvTable kp(test::read_file(r.dir + name));
    std::vector<slam::Pixel> pixels;
    for (size_t i = 0; i < kp.rows(); ++i)
      pixels.push_back({static_cast<uint16_t>(std::stoul(kp.cell(i, "x"))),
                        static_cast<uint16_t>(std::stoul(kp.cell(i, "y")))});
    std::snprintf(name, sizeof name, "/depth/%06u.png", frame);
    const cv::Mat depth = cv::imread(r.dir + name, cv::IMREAD_ANYDEPTH);
    ASSERT_EQ(depth.type(), CV_16UC1) << name;
    const slam::DepthImage image{depth.ptr<uint16_t>(0), 640, 480, 640, 1.0 / 5000};
    std::vector<uint16_t> match(queries[frame], slam::kNoMatch);
    for (const auto& [q, best] : accepted[frame]) match.at(q) = best;
    slam::TrackResult result;
    ASSERT_TRUE(tracker->track(pixels.data(), static_cast<unsigned>(pixels.size()), image,
                               frame ? match.data() : nullptr, frame, &result));
    cv::Matx33d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = result.world_from_camera.R(i, j);
    const cv::Vec4d q = vp::quaternion_of(R);
    const Eigen::Vector3d& t = result.world_from_camera.t;
    char line[320];
    std::snprintf(line, sizeof line, " %.17g %.17g %.17g %.17g %.17g %.17g %.17g", t.x(), t.y(),
                  t.z(), q[0], q[1], q[2], q[3]);
    EXPECT_EQ(iss[frame].text, line) << "frame " << frame;
  }
}

// A TUM RGB-D layout (rgb/, depth/, rgb.txt, depth.txt, groundtruth.txt)
// written from the renderer along the circle: grey PNGs, 16-bit depth at
// 5000 per metre, depth stamped 4 ms after its image (the reader associates
// them as the TUM tools do, within 20 ms), ground truth at 90 Hz (every
// image's instant among them). `broken` frames get an all-zero depth image,
// `blank` frames a flat grey image (no keypoints).
std::string write_tum_layout(const std::string& name, int frames, std::vector<int> broken = {},
                             std::vector<int> blank = {}) {
  const fs::path root = test::fresh_directory(name) + "/tum";
  fs::create_directories(root / "rgb");
  fs::create_directories(root / "depth");
  const vp::SyntheticScene scene("room_box", 7);
  const vp::Trajectory trajectory("circle", 0.5, 7);
  const vp::PinholeIntrinsics k = vp::PinholeIntrinsics::from_fov(640, 480, 60);
  std::string rgb = "# color images\n# timestamp filename\n";
  std::string depth_list = "# depth maps\n# timestamp filename\n";
  std::string truth = "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n";
  char line[256];
  for (int i = 0; i < frames; ++i) {
    const double t = i / 30.0;
    cv::Mat grey, depth;
    scene.render(trajectory.at(t), k, grey, depth);
    if (std::count(broken.begin(), broken.end(), i)) depth.setTo(0);
    if (std::count(blank.begin(), blank.end(), i)) grey.setTo(128);
    std::snprintf(line, sizeof line, "%.6f", 1300000000.0 + t);
    const std::string stamp = line;
    std::snprintf(line, sizeof line, "%.6f", 1300000000.0 + t + 0.004);
    const std::string depth_stamp = line;
    cv::imwrite((root / "rgb" / (stamp + ".png")).string(), grey);
    cv::imwrite((root / "depth" / (depth_stamp + ".png")).string(), depth);
    rgb += stamp + " rgb/" + stamp + ".png\n";
    depth_list += depth_stamp + " depth/" + depth_stamp + ".png\n";
  }
  for (int i = 0; i < frames * 3; ++i) {
    const double t = i / 90.0;
    const vp::Pose p = trajectory.at(t);
    const cv::Vec4d q = vp::quaternion_of(p.R);
    std::snprintf(line, sizeof line, "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", 1300000000.0 + t,
                  p.t[0], p.t[1], p.t[2], q[0], q[1], q[2], q[3]);
    truth += line;
  }
  test::write_file((root / "rgb.txt").string(), rgb);
  test::write_file((root / "depth.txt").string(), depth_list);
  test::write_file((root / "groundtruth.txt").string(), truth);
  // The scenario: frontend_rgbd_hw's platform with the layout as its source
  // and the intrinsics the renderer used (TUM's sequences do not carry them).
  std::snprintf(line, sizeof line,
                "      fx: %.17g\n      fy: %.17g\n      cx: %.17g\n      cy: %.17g\n", k.fx, k.fy,
                k.cx, k.cy);
  std::string yaml = test::read_file(scenario_file("frontend_rgbd_hw"));
  const std::string from = yaml.substr(yaml.find("  source:\n"));
  yaml = yaml.substr(0, yaml.find("  source:\n")) +
         "  source:\n    kind: tum\n    path: " + root.string() + "\n    intrinsics:\n" + line +
         from.substr(from.find("software:"));
  const std::string file = (root.parent_path() / "tum.yaml").string();
  test::write_file(file, yaml);
  return file;
}

std::string ate_summary(const std::string& dir) {
  return test::read_file(dir + "/ate.json");
}

TEST(FrontendTum, ALayoutWrittenFromTheRendererIsTrackedAsAccurately) {
  const std::string scenario = write_tum_layout("frontend_tum", 61);
  const RunResult r = run_scenario(scenario, "frontend_tum_run");
  expect_a_good_run(r);
  // The poses carry the layout's own timestamps.
  const std::vector<TumPose> estimate = read_tum(r.dir + "/trajectory.tum");
  ASSERT_FALSE(estimate.empty());
  EXPECT_EQ(estimate.front().stamp, "1300000000.000000");
  EXPECT_EQ(estimate[30].stamp, "1300000001.000000") << ate_summary(r.dir);
}

TEST(FrontendTum, AFrameWithoutDepthOrKeypointsIsLostAndItsPoseHeld) {
  const std::string scenario = write_tum_layout("frontend_tum_lost", 61, {20}, {35});
  const RunResult r = run_scenario(scenario, "frontend_tum_lost_run");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.err;
  const test::CsvTable frames(test::read_file(r.dir + "/frames.csv"));
  const std::vector<TumPose> estimate = read_tum(r.dir + "/trajectory.tum");
  ASSERT_EQ(estimate.size(), 60u);
  for (size_t i = 0; i < 60; ++i) {
    const bool bad = i == 20 || i == 35;
    EXPECT_EQ(frames.cell(i, "tracking_lost"), bad ? "1" : "0") << i;
    EXPECT_TRUE(estimate[i].t.allFinite() && estimate[i].q.coeffs().allFinite()) << i;
    if (bad) {
      EXPECT_EQ(estimate[i].text, estimate[i - 1].text) << i;  // the pose held
    }
  }
  EXPECT_EQ(frames.cell(35, "keypoints"), "0");
  const nlohmann::json ate = json_file(r.dir + "/ate.json");
  EXPECT_EQ(ate["tracking_lost"].get<uint64_t>(), 2u);
  // Only the two held poses are off (by a frame's motion, 17 mm).
  EXPECT_LE(ate["ate_m"]["rmse"].get<double>(), 0.01 * ate["path_length_m"].get<double>());
}

TEST(FrontendErrors, AFrontEndWithoutADepthStreamOrIntrinsicsIsRefused) {
  const RunResult no_depth = run_scenario(scenario_file("frontend_rgbd_hw"), "frontend_no_depth",
                                          {"platform.depth_vdma.enabled=false"});
  EXPECT_NE(no_depth.result.exit_code, 0);
  EXPECT_NE(no_depth.result.err.find("depth_vdma"), std::string::npos) << no_depth.result.err;
  // A TUM layout without camera.source.intrinsics: the firmware says so.
  std::string yaml = test::read_file(write_tum_layout("frontend_no_intrinsics", 3));
  yaml.erase(yaml.find("    intrinsics:\n"),
             yaml.find("software:") - yaml.find("    intrinsics:\n"));
  const std::string file = test::fresh_directory("frontend_no_intrinsics_yaml") + "/s.yaml";
  test::write_file(file, yaml);
  const RunResult no_model = run_scenario(file, "frontend_no_intrinsics_run", {"run.frames=2"});
  EXPECT_NE(no_model.result.exit_code, 0);
  EXPECT_NE(test::read_file(no_model.dir + ".failed/console.log").find("intrinsics are unknown"),
            std::string::npos);
}

}  // namespace
