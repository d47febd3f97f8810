// The tracker end to end (scenarios/track_*_corr.yaml): the correlator IP and
// the CPU give the same results for every slot of every frame and the same
// tracks when every frame is processed; the tracks follow the synthetic
// ground truth; both runs report their frame rate and period.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "ip/correlator/config.h"
#include "ip/correlator/popcount.h"
#include "tests/support/csv.h"
#include "tests/support/process.h"
#include "tests/support/texture_frames.h"
#include "vp/camera/video_timing.h"
#include "vp/scenario/scenario.h"

namespace {

std::string run(const std::string& scenario, const std::string& name,
                std::vector<std::string> sets = {}) {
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

std::vector<std::vector<double>> csv_rows(const std::string& path) {
  std::istringstream in(test::read_file(path));
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) row.push_back(c.empty() ? NAN : std::stod(c));
    rows.push_back(row);
  }
  return rows;
}

struct Pose {
  double t[3], q[4];  // camera to world: translation, quaternion x y z w
  void rotate(const double v[3], double out[3]) const {
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; ++i) out[i] = r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2];
  }
  void rotate_back(const double v[3], double out[3]) const {  // R^T v
    const Pose inverse{{0, 0, 0}, {-q[0], -q[1], -q[2], q[3]}};
    inverse.rotate(v, out);
  }
};

}  // namespace

TEST(Tracking, HwAndSwCorrelationGiveTheSameResultsForEverySlotOfEveryFrame) {
  // Every frame in order (drop_late_frames: false) at 10 fps with the same
  // motion per frame as at 30 fps, so the CPU keeps up.
  const std::vector<std::string> sets = {"camera.fps=10", "camera.source.speed_mps=0.1",
                                         "software.track.drop_late_frames=false", "run.frames=20"};
  const std::string hw = run("track_hw_corr.yaml", "track-hw-every", sets);
  std::vector<std::string> sw_sets = sets;
  sw_sets.push_back("software.mapping.correlate=sw");
  const std::string sw = run("track_hw_corr.yaml", "track-sw-every", sw_sets);
  const std::string hw_correlations = test::read_file(hw + "/correlations.csv");
  EXPECT_EQ(hw_correlations, test::read_file(sw + "/correlations.csv"));
  EXPECT_EQ(test::read_file(hw + "/tracks.csv"), test::read_file(sw + "/tracks.csv"));
  const auto slots = csv_rows(hw + "/correlations.csv");
  EXPECT_GT(slots.size(), 19u * 15u);  // 19 frames with tracks to search, most of 20 slots
  for (const auto& f : csv_rows(hw + "/frames.csv")) {
    if (f[0] >= 20) continue;
    EXPECT_EQ(f[7], 1) << "frame " << f[0] << " not processed";  // processed
  }
  EXPECT_NE(test::read_file(sw + "/console.log").find("correlation on the CPU"), std::string::npos);
}

TEST(Tracking, TracksFollowTheSyntheticGroundTruth) {
  // Each track's point: back-projected from its first frame with the
  // renderer's depth and pose; reprojected into every later frame it was
  // matched in. The mean distance to the tracked position is under 1 px.
  const std::string dir = run("track_hw_corr.yaml", "track-truth", {"run.dump_depth=true"});
  std::map<int, Pose> poses;
  {
    std::istringstream in(test::read_file(dir + "/groundtruth.tum"));
    std::string line;
    int frame = 0;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream f(line);
      double stamp;
      Pose p;
      f >> stamp >> p.t[0] >> p.t[1] >> p.t[2] >> p.q[0] >> p.q[1] >> p.q[2] >> p.q[3];
      poses[frame++] = p;
    }
  }
  const double fx = 554.256258422, cx = 319.5, cy = 239.5;  // intrinsics.yaml (60 deg, VGA)
  EXPECT_NE(test::read_file(dir + "/intrinsics.yaml").find("fx: 554.256258422"), std::string::npos);
  struct Start {
    double world[3];
  };
  std::map<int, Start> starts;
  double error_sum = 0;
  size_t observations = 0;
  for (const auto& row : csv_rows(dir + "/tracks.csv")) {
    const int frame = static_cast<int>(row[0]), track = static_cast<int>(row[1]);
    const double x = row[2], y = row[3];
    if (!starts.count(track)) {
      char name[32];
      std::snprintf(name, sizeof name, "/depth/%06d.png", frame);
      const cv::Mat depth = cv::imread(dir + name, cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(depth.empty()) << name;
      const double z = depth.at<uint16_t>(static_cast<int>(y), static_cast<int>(x)) / 5000.0;
      const double camera[3] = {(x - cx) / fx * z, (y - cy) / fx * z, z};
      Start s;
      poses.at(frame).rotate(camera, s.world);
      for (int i = 0; i < 3; ++i) s.world[i] += poses.at(frame).t[i];
      starts[track] = s;
      continue;
    }
    const Pose& p = poses.at(frame);
    const double rel[3] = {starts[track].world[0] - p.t[0], starts[track].world[1] - p.t[1],
                           starts[track].world[2] - p.t[2]};
    double camera[3];
    p.rotate_back(rel, camera);
    const double u = fx * camera[0] / camera[2] + cx, v = fx * camera[1] / camera[2] + cy;
    error_sum += std::hypot(u - x, v - y);
    ++observations;
  }
  ASSERT_GT(observations, 500u);
  const double mean = error_sum / static_cast<double>(observations);
  EXPECT_LT(mean, 1.0) << observations << " observations";
  std::cout << "mean reprojection error " << mean << " px over " << observations
            << " observations of " << starts.size() << " tracks\n";
}

TEST(Tracking, BothMappingsReportTheirFrameRateAndPeriod) {
  const std::string hw_dir = run("track_hw_corr.yaml", "track-hw-fps", {"run.frames=20"});
  const std::string sw_dir = run("track_sw_corr.yaml", "track-sw-fps", {"run.frames=20"});
  const auto hw = nlohmann::json::parse(test::read_file(hw_dir + "/metrics.json"));
  const auto sw = nlohmann::json::parse(test::read_file(sw_dir + "/metrics.json"));
  // The IP keeps up with the camera: a frame processed every frame period
  // (h_total x v_total pixel clocks), to within the firmware's jitter.
  const vp::Scenario s =
      vp::config::load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/track_hw_corr.yaml");
  const vp::VideoTiming timing = vp::VideoTiming::from(s.camera);  // camera.fps sets the clock
  const double period_ms =
      static_cast<double>(timing.frame_clocks) / static_cast<double>(timing.pixel_clock_hz) * 1e3;
  EXPECT_NEAR(hw["camera"]["frame_period_ns"].get<double>(), period_ms * 1e6, 1e-3);
  EXPECT_NEAR(hw["frames"]["period_ms"]["mean"].get<double>(), period_ms, 1e-3 * period_ms);
  EXPECT_NEAR(hw["frames"]["fps"].get<double>(), 1e3 / period_ms, 1e-3 * 1e3 / period_ms);
  EXPECT_EQ(hw["frames"]["count"], hw["frames"]["started"]);
  // The CPU's search takes longer than a frame: frames are skipped.
  EXPECT_LT(sw["frames"]["fps"].get<double>(), 1e3 / period_ms);
  EXPECT_GT(sw["frames"]["started"].get<int>(), sw["frames"]["count"].get<int>());
  // Both: the figures are those of frames.csv's done frames (fps over the
  // first to the last done time, periods between consecutive done frames).
  for (const auto& [dir, m] : {std::pair{hw_dir, hw}, std::pair{sw_dir, sw}}) {
    SCOPED_TRACE(dir);
    const std::string csv = test::read_file(dir + "/frames.csv");
    std::vector<double> done;
    const auto started = m["frames"]["started"].get<size_t>();
    for (size_t n = 0; n < started; ++n) {
      const std::string t = test::csv_cell(csv, n, "t_done_ns");
      if (!t.empty()) done.push_back(std::stod(t));
    }
    ASSERT_EQ(done.size(), m["frames"]["count"].get<size_t>());
    ASSERT_GE(done.size(), 3u);
    const double span_ms = (done.back() - done.front()) / 1e6;
    const double periods = static_cast<double>(done.size() - 1);
    EXPECT_NEAR(m["frames"]["fps"].get<double>(), periods / span_ms * 1e3, 1e-6);
    EXPECT_NEAR(m["frames"]["period_ms"]["mean"].get<double>(), span_ms / periods, 1e-6);
    double worst = 0, sum_sq = 0;
    for (size_t i = 1; i < done.size(); ++i) {
      const double p = (done[i] - done[i - 1]) / 1e6;
      worst = std::max(worst, p);
      sum_sq += (p - span_ms / periods) * (p - span_ms / periods);
    }
    EXPECT_NEAR(m["frames"]["period_ms"]["p99"].get<double>(), worst, 1e-6);  // under 100 periods
    EXPECT_NEAR(m["frames"]["period_ms"]["std"].get<double>(), std::sqrt(sum_sq / periods), 1e-6);
  }
}

TEST(Tracking, CorrelatorPclkReportsWhatEachPopcountSustains) {
  const auto m = nlohmann::json::parse(
      test::read_file(run("correlator_pclk.yaml", "correlator-pclk") + "/metrics.json"));
  const auto& v = m["ips"]["correlator"]["variants"];
  // One pixel per clock: a variant's frame rate is its fmax over the
  // scenario's h_total x v_total clocks per frame.
  const vp::Scenario s =
      vp::config::load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/correlator_pclk.yaml");
  const double frame_clocks = static_cast<double>(s.camera.h_total * s.camera.v_total);
  const std::string chosen = s.device<vp::CorrelatorConfig>("correlator").popcount;
  ASSERT_EQ(v.size(), std::size(correlator::kPopcountVariants));
  for (const correlator::PopcountVariant& variant : correlator::kPopcountVariants) {
    const auto& got = v[variant.name];
    EXPECT_EQ(got["stages"], variant.stages) << variant.name;
    EXPECT_DOUBLE_EQ(got["max_pclk_MHz"].get<double>(), variant.fmax_hz / 1e6) << variant.name;
    EXPECT_NEAR(got["max_fps"].get<double>(), variant.fmax_hz / frame_clocks, 1e-9) << variant.name;
    // Window taps, the popcount's stages, the compare-and-keep register.
    if (chosen == variant.name) {
      EXPECT_EQ(m["ips"]["correlator"]["pipeline_clocks"], 1 + variant.stages + 1);
    }
  }
  // Above lut6's fmax: refused, unless allowed, then a warning.
  const std::string dir = test::fresh_directory("correlator-overclock");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", std::string(SLAMVP_SOURCE_DIR) + "/scenarios/correlator_pclk.yaml",
       "--out", dir + "/run", "--set", "camera.pclk_hz=165 MHz", "--set",
       "ips.correlator.allow_overclock=true", "--set", "run.sim_time=2 ms"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("above the correlator's fmax 160.436 MHz"), std::string::npos) << r.err;
}

TEST(Tracking, EveryFrameInOrderOnATooSlowCpuEndsTheRunSayingWhy) {
  // 30 fps, the search on the CPU, no frame dropped: the CPU falls ~30 ms
  // further behind each frame until a frame's list or pixels are overwritten.
  const std::string dir = test::fresh_directory("track-too-slow");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", std::string(SLAMVP_SOURCE_DIR) + "/scenarios/track_sw_corr.yaml",
       "--out", dir + "/run", "-q", "--set", "software.track.drop_late_frames=false"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the firmware exited with code 1"), std::string::npos) << r.err;
  const std::string console = test::read_file(dir + "/run.failed/console.log");
  EXPECT_TRUE(console.find("was overwritten") != std::string::npos ||
              console.find("(overwritten, or a DMA error)") != std::string::npos)
      << console;
}

TEST(Tracking, SameScenarioAndSeedGiveIdenticalOutputs) {
  const std::vector<std::string> sets = {"run.frames=8"};
  const std::string a = run("track_sw_corr.yaml", "track-repeat-a", sets);
  const std::string b = run("track_sw_corr.yaml", "track-repeat-b", sets);
  for (const char* f :
       {"frames.csv", "trace.json", "tracks.csv", "correlations.csv", "console.log"})
    EXPECT_EQ(test::read_file(a + "/" + f), test::read_file(b + "/" + f)) << f;
  auto metrics = [](const std::string& dir) {
    auto m = nlohmann::json::parse(test::read_file(dir + "/metrics.json"));
    m.erase("host");  // wall-clock figures, and only those, differ
    return m;
  };
  EXPECT_EQ(metrics(a), metrics(b));
}

namespace {

// The rows of tracks.csv where a track first appears: its seed.
std::vector<std::vector<double>> seeds(const std::string& dir) {
  std::vector<std::vector<double>> out;
  std::set<int> seen;
  for (const auto& row : csv_rows(dir + "/tracks.csv")) {
    if (seen.insert(static_cast<int>(row[1])).second) out.push_back(row);
  }
  return out;
}

}  // namespace

TEST(Tracking, HwAndSwTracksAgreeAtEverySizeWithSeedsOverTheWholeWidth) {
  // Only camera.width/height given (the timing derived), every frame in
  // order: the correlator and the CPU give the same correlations and tracks
  // in lockstep, on the synthetic camera turning and on a scrolling texture
  // written at that size, where tracks are seeded up to the right edge.
  struct Size {
    unsigned width, height;
  };
  for (const Size size :
       {Size{584, 388}, Size{752, 480}, Size{1241, 376}, Size{1280, 720}, Size{640, 480}}) {
    const std::string name = std::to_string(size.width) + "x" + std::to_string(size.height);
    SCOPED_TRACE(name);
    const std::string frames = test::fresh_directory("track-size-frames-" + name) + "/frames";
    test::write_scrolling_texture(frames, static_cast<int>(size.width),
                                  static_cast<int>(size.height), 6);
    const std::vector<std::string> common = {"camera.width=" + std::to_string(size.width),
                                             "camera.height=" + std::to_string(size.height),
                                             "camera.fps=10",
                                             "software.track.drop_late_frames=false"};
    const std::vector<std::pair<std::string, std::vector<std::string>>> sources = {
        {"synthetic", {"camera.source.speed_mps=0.1", "run.frames=8"}},
        {"folder", {"camera.source.kind=folder", "camera.source.path=" + frames, "run.frames=0"}}};
    for (const auto& [source, source_sets] : sources) {
      SCOPED_TRACE(source);
      std::vector<std::string> sets = common;
      sets.insert(sets.end(), source_sets.begin(), source_sets.end());
      const std::string hw = run("track_hw_corr.yaml", "track-size-hw-" + source + name, sets);
      sets.push_back("software.mapping.correlate=sw");
      const std::string sw = run("track_hw_corr.yaml", "track-size-sw-" + source + name, sets);
      EXPECT_EQ(test::read_file(hw + "/correlations.csv"),
                test::read_file(sw + "/correlations.csv"));
      EXPECT_EQ(test::read_file(hw + "/tracks.csv"), test::read_file(sw + "/tracks.csv"));
      EXPECT_GT(csv_rows(hw + "/tracks.csv").size(), 5u * 20u);  // tracks live on
      double rightmost = 0, lowest = 0;
      for (const auto& seed : seeds(hw)) {
        rightmost = std::max(rightmost, seed[2]);
        lowest = std::max(lowest, seed[3]);
      }
      EXPECT_LT(rightmost, size.width);
      EXPECT_LT(lowest, size.height);
      if (source == "folder") {
        EXPECT_GE(rightmost + 32, size.width);
      }
    }
  }
}

TEST(Tracking, AFolderSourceAtItsOwnSizeEndsTheRunWithOrWithoutSkippedFrames) {
  // Ten 752 x 480 frames on disk. Every frame in order at 10 fps: all ten
  // processed, HW and SW tracks equal. At 30 fps with the search on the CPU
  // and drop_late_frames: frames are skipped, and the run still ends when the
  // source runs out and its last frame is done (it once waited for the
  // skipped frames until run.sim_time).
  const std::string frames = test::fresh_directory("track-folder-frames") + "/frames";
  test::write_scrolling_texture(frames, 752, 480, 10);
  const std::vector<std::string> folder = {"camera.source.kind=folder",
                                           "camera.source.path=" + frames, "camera.width=752",
                                           "camera.height=480", "run.frames=0"};
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.begin(), folder.begin(), folder.end());
    return more;
  };
  const std::string hw = run("track_hw_corr.yaml", "track-folder-hw",
                             with({"camera.fps=10", "software.track.drop_late_frames=false"}));
  const std::string sw = run("track_hw_corr.yaml", "track-folder-sw",
                             with({"camera.fps=10", "software.track.drop_late_frames=false",
                                   "software.mapping.correlate=sw"}));
  EXPECT_EQ(test::read_file(hw + "/tracks.csv"), test::read_file(sw + "/tracks.csv"));
  double rightmost = 0;
  for (const auto& seed : seeds(hw)) rightmost = std::max(rightmost, seed[2]);
  EXPECT_GE(rightmost + 32, 752);
  for (const std::string& dir : {hw, sw}) {
    const auto m = nlohmann::json::parse(test::read_file(dir + "/metrics.json"));
    EXPECT_EQ(m["end_reason"], "source_end") << dir;
    EXPECT_EQ(m["frames"]["count"], 10) << dir;
  }

  const std::string late = run("track_sw_corr.yaml", "track-folder-late", with({}));
  const auto m = nlohmann::json::parse(test::read_file(late + "/metrics.json"));
  EXPECT_EQ(m["end_reason"], "source_end");
  EXPECT_EQ(m["frames"]["started"], 10);
  unsigned skipped = 0, processed = 0;
  for (const auto& f : csv_rows(late + "/frames.csv")) (f[7] == 1 ? processed : skipped) += 1;
  EXPECT_GT(skipped, 0u);
  EXPECT_EQ(processed, m["frames"]["count"].get<unsigned>());
  EXPECT_EQ(processed + skipped, 10u);
}

TEST(Tracking, FramesWithoutCornersGiveNoTracksAndTheRunEndsCleanly) {
  // 1241 x 376 frames of a data-set folder that have no corners (no tracks,
  // correlator DONE with no slot, around the VDMA's completion) must not
  // abort the kernel with two drivers of the GIC's IRQ line. With h_total
  // 1245, 1300 or 1400 the run ends with the source, no tracks.
  const std::string frames = test::fresh_directory("track-flat-frames") + "/frames";
  std::filesystem::create_directories(frames);
  for (int n = 0; n < 4; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "/flat_%02d.png", n);
    ASSERT_TRUE(cv::imwrite(frames + name, cv::Mat(376, 1241, CV_8UC1, cv::Scalar(90 + n))));
  }
  for (const int h_total : {1245, 1300, 1400}) {
    SCOPED_TRACE(h_total);
    const std::string dir =
        run("track_hw_corr.yaml", "track-flat-" + std::to_string(h_total),
            {"camera.source.kind=folder", "camera.source.path=" + frames, "camera.width=1241",
             "camera.height=376", "camera.h_total=" + std::to_string(h_total), "run.frames=0"});
    const auto m = nlohmann::json::parse(test::read_file(dir + "/metrics.json"));
    EXPECT_EQ(m["end_reason"], "source_end");
    EXPECT_EQ(m["frames"]["count"], 4);
    EXPECT_EQ(csv_rows(dir + "/tracks.csv").size(), 0u);
  }
}

TEST(Tracking, ASearchOverrunByTheCameraDropsThatFrameAndTheRunGoesOn) {
  // With drop_late_frames, a CPU search still running when the VDMA ring
  // comes round to its frame drops that frame as late and tracking goes on
  // from the newest; ending the run there would make every long
  // track_sw_corr run fail.
  // With windows of half-size 20 (growing with misses up to 48) some
  // searches outlast the ring within 12 frames.
  const std::string dir =
      run("track_sw_corr.yaml", "track-sw-overrun",
          {"software.track.window=20", "run.frames=12", "run.trace.categories=[]"});
  const std::string console = test::read_file(dir + "/console.log");
  const size_t at = console.find(" overwritten during its search: dropped");
  ASSERT_NE(at, std::string::npos) << console;
  const size_t start = console.rfind("track: frame ", at);
  const int dropped = std::stoi(console.substr(start + 13, at - start - 13));
  const auto m = nlohmann::json::parse(test::read_file(dir + "/metrics.json"));
  EXPECT_EQ(m["frames"]["count"], 12);
  EXPECT_EQ(m["end_reason"], "frames");
  bool seen = false;
  for (const auto& f : csv_rows(dir + "/frames.csv")) {
    if (static_cast<int>(f[0]) != dropped) continue;
    seen = true;
    EXPECT_EQ(f[7], 0);  // processed: no, a skipped frame
  }
  EXPECT_TRUE(seen);
  for (const auto& row : csv_rows(dir + "/tracks.csv"))
    EXPECT_NE(static_cast<int>(row[0]), dropped);
}

TEST(Tracking, ACpuThatOverrunsEverySearchEndsTheRunSayingWhy) {
  // With windows of half-size 40 every CPU search outlasts the ring: rather
  // than drop frame after frame until run.sim_time, the firmware gives up
  // after 8 in a row and says why. (Each overrun counts a miss, so after 4
  // the tracks are dropped and fresh ones tried: a frame with no track to
  // search does not end the row. With windows growing to 48 a search spans
  // up to 24 frames: the 8 take about 6 s.)
  const std::string dir = test::fresh_directory("track-sw-hopeless");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", std::string(SLAMVP_SOURCE_DIR) + "/scenarios/track_sw_corr.yaml",
       "--out", dir + "/run", "-q", "--set", "software.track.window=40", "--set",
       "run.trace.categories=[]", "--set", "run.sim_time=10 s"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the firmware exited with code 1"), std::string::npos) << r.err;
  const std::string console = test::read_file(dir + "/run.failed/console.log");
  EXPECT_NE(console.find("track: 8 searches in a row (20 tracks, window 40) outlasted the VDMA "
                         "ring of 8 frames: the CPU cannot keep up with this camera"),
            std::string::npos);
  // Every search overran: exactly the 8 frames it dropped before giving up.
  size_t dropped = 0;
  for (size_t at = console.find("during its search: dropped"); at != std::string::npos;
       at = console.find("during its search: dropped", at + 1))
    ++dropped;
  EXPECT_EQ(dropped, 8u) << console;
}
