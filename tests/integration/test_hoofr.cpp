// The HOOFR front end end to end (scenarios/hoofr_*.yaml, the hoofr app on
// the ISS): the IPs and the CPU give byte-identical keypoints and matches
// frame for frame; the accepted matches are right by the synthetic ground
// truth; matching time grows with the offered DDR load and its compare
// phase does not; the figures an architect compares are in metrics.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "tests/support/process.h"

namespace fs = std::filesystem;

namespace {

std::string run(const std::string& scenario, const std::string& name,
                const std::vector<std::string>& sets = {}) {
  const std::string dir = test::fresh_directory(name);
  std::vector<std::string> argv{
      SLAMVP_BINARY, "run",        std::string(SLAMVP_SOURCE_DIR) + "/scenarios/" + scenario,
      "--out",       dir + "/run", "-q"};
  for (const auto& s : sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  const auto r = test::run_process(argv);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir + "/run";
}

std::vector<std::vector<std::string>> csv(const std::string& path) {
  std::istringstream in(test::read_file(path));
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) row.push_back(c);
    if (!line.empty() && line.back() == ',') row.emplace_back();
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json metrics(const std::string& dir) {
  return nlohmann::json::parse(test::read_file(dir + "/metrics.json"));
}

// Every file of a run's hoofr/ directory, by name.
std::map<std::string, std::string> keypoint_dumps(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir + "/hoofr"))
    files[e.path().filename().string()] = test::read_file(e.path().string());
  return files;
}

struct Pose {
  double t[3], q[4];  // camera to world: translation, quaternion x y z w
  void rotate(const double v[3], double out[3], bool inverse = false) const {
    const double s = inverse ? -1 : 1;
    const double x = s * q[0], y = s * q[1], z = s * q[2], w = q[3];
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; ++i) out[i] = r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2];
  }
};

std::vector<Pose> poses(const std::string& dir) {
  std::vector<Pose> out;
  std::istringstream in(test::read_file(dir + "/groundtruth.tum"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    double stamp;
    Pose p;
    f >> stamp >> p.t[0] >> p.t[1] >> p.t[2] >> p.q[0] >> p.q[1] >> p.q[2] >> p.q[3];
    out.push_back(p);
  }
  return out;
}

double yaml_number(const std::string& text, const std::string& key) {
  const size_t at = text.find(key + ":");
  EXPECT_NE(at, std::string::npos) << key;
  return std::stod(text.substr(at + key.size() + 1));
}

}  // namespace

TEST(Hoofr, HwAndSwGiveByteIdenticalKeypointsAndMatchesInLockstep) {
  // Every frame processed by both (the CPU keeps up at 10 fps at VGA and 4
  // fps at 720p; the camera moves as far per frame as at 30 fps).
  for (const auto& [scenario, fps, speed] :
       {std::tuple{"hoofr_vga", "10", "0.1"}, std::tuple{"hoofr_720p", "4", "0.04"}}) {
    const std::vector<std::string> sets = {std::string("camera.fps=") + fps,
                                           std::string("camera.source.speed_mps=") + speed,
                                           "run.frames=6", "run.sim_time=3 s"};
    const std::string name = scenario;
    const std::string hw = run(name + "_hw.yaml", name + "-hw-lockstep", sets);
    const std::string sw = run(name + "_sw.yaml", name + "-sw-lockstep", sets);
    const auto hw_keypoints = keypoint_dumps(hw), sw_keypoints = keypoint_dumps(sw);
    ASSERT_GE(hw_keypoints.size(), 6u) << name;
    EXPECT_EQ(hw_keypoints, sw_keypoints) << name;
    const std::string hw_matches = test::read_file(hw + "/matches.csv");
    ASSERT_GT(csv(hw + "/matches.csv").size(), 5u * 500u) << name;
    EXPECT_EQ(hw_matches, test::read_file(sw + "/matches.csv")) << name;
    // accepted: the software's rule with software.hoofr's defaults (a
    // distance at most 64 and below 80 % of the second best's, or no second).
    size_t accepted = 0;
    for (const auto& m : csv(hw + "/matches.csv")) {
      ASSERT_EQ(m.size(), 6u);
      const bool none = m[2].empty(), single = m[4].empty();
      const bool want = !none && std::stoi(m[3]) <= 64 &&
                        (single || 100 * std::stoi(m[3]) < 80 * std::stoi(m[4]));
      EXPECT_EQ(m[5], want ? "1" : "0") << name << " frame " << m[0] << " query " << m[1];
      accepted += want;
    }
    EXPECT_GT(accepted, 2000u) << name;
    for (const auto& row : csv(sw + "/frames.csv")) {
      if (std::stoi(row[0]) >= 6) continue;
      EXPECT_EQ(row[7], "1") << name << " frame " << row[0] << " not processed by the CPU";
    }
    EXPECT_NE(
        test::read_file(sw + "/console.log").find("extraction on the CPU, matching on the CPU"),
        std::string::npos);
  }
}

TEST(Hoofr, AcceptedMatchesReprojectWithinTwoPixels) {
  // Each accepted match: the previous frame's keypoint back-projected with
  // the renderer's depth and pose, reprojected into the current frame with
  // its pose; the current keypoint it was matched to lies within 2 px of
  // that for at least 90 % of the accepted matches.
  const std::string dir = run("hoofr_vga_hw.yaml", "hoofr-truth", {"run.dump_depth=true"});
  const std::vector<Pose> truth = poses(dir);
  const std::string intrinsics = test::read_file(dir + "/intrinsics.yaml");
  const double fx = yaml_number(intrinsics, "fx"), fy = yaml_number(intrinsics, "fy");
  const double cx = yaml_number(intrinsics, "cx"), cy = yaml_number(intrinsics, "cy");
  std::map<int, std::vector<std::vector<std::string>>> keypoints;
  const auto keypoints_of = [&](int frame) -> const std::vector<std::vector<std::string>>& {
    if (!keypoints.count(frame)) {
      char name[40];
      std::snprintf(name, sizeof name, "/hoofr/frame_%06d.csv", frame);
      keypoints[frame] = csv(dir + name);
    }
    return keypoints[frame];
  };
  size_t accepted = 0, right = 0;
  for (const auto& m : csv(dir + "/matches.csv")) {
    if (m[5] != "1") continue;
    const int frame = std::stoi(m[0]);
    const auto& previous = keypoints_of(frame - 1)[std::stoul(m[1])];
    const auto& current = keypoints_of(frame)[std::stoul(m[2])];
    const double x = std::stod(previous[0]), y = std::stod(previous[1]);
    char name[32];
    std::snprintf(name, sizeof name, "/depth/%06d.png", frame - 1);
    static std::map<std::string, cv::Mat> depths;
    if (!depths.count(name)) depths[name] = cv::imread(dir + name, cv::IMREAD_UNCHANGED);
    const cv::Mat& depth = depths[name];
    ASSERT_FALSE(depth.empty()) << name;
    const double z = depth.at<uint16_t>(static_cast<int>(y), static_cast<int>(x)) / 5000.0;
    const double camera[3] = {(x - cx) / fx * z, (y - cy) / fy * z, z};
    double world[3], rel[3], seen[3];
    truth.at(static_cast<size_t>(frame - 1)).rotate(camera, world);
    for (int i = 0; i < 3; ++i)
      rel[i] = world[i] + truth[static_cast<size_t>(frame - 1)].t[i] -
               truth[static_cast<size_t>(frame)].t[i];
    truth[static_cast<size_t>(frame)].rotate(rel, seen, true);
    const double u = fx * seen[0] / seen[2] + cx, v = fy * seen[1] / seen[2] + cy;
    const double error = std::hypot(u - std::stod(current[0]), v - std::stod(current[1]));
    ++accepted;
    right += error <= 2.0;
  }
  ASSERT_GT(accepted, 5000u);
  const double fraction = static_cast<double>(right) / static_cast<double>(accepted);
  std::cout << right << " of " << accepted << " accepted matches within 2 px (" << 100 * fraction
            << " %)\n";
  EXPECT_GE(fraction, 0.90);
}

TEST(Hoofr, MatchingTimeGrowsWithTheOfferedLoadAndComparingDoesNot) {
  // hoofr_contention at five loads: no traffic, then HP1 offering 1.2, 1.6,
  // 2.0 and 2.4 GB/s (GP0 a third of it). The matcher's time per frame never
  // falls as the load rises and is well above the idle one at the top; its
  // compare phase is the same at every load (it does not touch the bus).
  struct Load {
    int hp1;
    double match_ms = 0, compare_ms = 0, read_ms = 0;
  };
  std::vector<Load> loads = {{0}, {1200}, {1600}, {2000}, {2400}};
  for (Load& l : loads) {
    std::vector<std::string> sets = {"run.frames=3", "run.protocol_checks=false"};
    if (l.hp1 == 0) {
      sets.push_back("traffic.0.start=100 s");  // never, in this run
      sets.push_back("traffic.1.start=100 s");
    } else {
      sets.push_back("traffic.0.bandwidth_MBps=" + std::to_string(l.hp1));
      sets.push_back("traffic.1.bandwidth_MBps=" + std::to_string(l.hp1 / 3));
    }
    const auto m =
        metrics(run("hoofr_contention.yaml", "hoofr-load-" + std::to_string(l.hp1), sets));
    l.match_ms = m["hoofr_match"]["match_time_ms"]["mean"].get<double>();
    l.compare_ms = m["hoofr_match"]["compare_time_ms"]["mean"].get<double>();
    l.read_ms = m["hoofr_match"]["read_time_ms"]["mean"].get<double>();
    std::cout << "HP1 " << l.hp1 << " MB/s: match " << l.match_ms << " ms (read " << l.read_ms
              << ", compare " << l.compare_ms << "), DDR "
              << m["ddr"]["bandwidth_MBps"].get<double>() << " MB/s\n";
  }
  for (size_t i = 1; i < loads.size(); ++i) {
    EXPECT_GE(loads[i].match_ms, loads[i - 1].match_ms) << loads[i].hp1 << " MB/s";
    EXPECT_GE(loads[i].read_ms, loads[i - 1].read_ms) << loads[i].hp1 << " MB/s";
    EXPECT_DOUBLE_EQ(loads[i].compare_ms, loads[0].compare_ms) << loads[i].hp1 << " MB/s";
  }
  EXPECT_GT(loads.back().match_ms, 1.5 * loads.front().match_ms);
}

TEST(Hoofr, MetricsHaveTheFrontEndsFigures) {
  // What an architect compares between hoofr_*_hw and hoofr_*_sw.
  const std::string dir = run("hoofr_vga_hw.yaml", "hoofr-metrics", {"run.frames=4"});
  const auto m = metrics(dir);
  for (const char* h : {"keypoints_per_frame", "matches_per_frame", "extract_latency_ms"}) {
    EXPECT_GT(m["hoofr"][h]["mean"].get<double>(), 0) << h;
    EXPECT_TRUE(m["hoofr"][h].contains("p99")) << h;
  }
  for (const char* s : {"extract_ms", "match_ms"}) {
    EXPECT_GT(m["stages"][s]["mean"].get<double>(), 0) << s;
    EXPECT_TRUE(m["stages"][s].contains("p99")) << s;
  }
  EXPECT_GT(m["hoofr_match"]["cycles_per_match"].get<double>(), 0);
  EXPECT_GT(m["hoofr"]["cpu_cycles_per_match"].get<double>(), 0);
  EXPECT_NEAR(m["frames"]["fps"].get<double>(), 30, 0.1);
  EXPECT_EQ(m["ips"]["hoofr_extract"]["line_buffer_bytes"], 60 * 640);
  EXPECT_EQ(m["ips"]["hoofr_match"]["staging_bytes"], 65536);
  // frames.csv: each frame's keypoints, matches and stage times.
  const auto rows = csv(dir + "/frames.csv");
  const std::string header = test::read_file(dir + "/frames.csv").substr(0, 200);
  EXPECT_NE(header.find("t_keypoints_ns,keypoints"), std::string::npos) << header;
  EXPECT_NE(header.find("extract_ns,match_ns"), std::string::npos) << header;
}
