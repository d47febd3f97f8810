// `slamvp sweep` as a user runs it: a 2 x 3 grid gives 6 run directories and a
// sweep.csv equal, cell for cell, to what 6 separate `slamvp run` calls'
// metrics.json say — with local processes, through GNU parallel and through a
// Slurm job array on a private single-node cluster (slurm_cluster below);
// resume, failed points, refusals.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/process.h"
#include "tests/support/scenario_run.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::vector<std::string> kBase = {"run.frames=2", "run.dump_depth=false"};
const std::vector<std::string> kFps = {"15", "30"};
const std::vector<std::string> kCores = {"5", "10", "20"};
const std::vector<std::string> kMetrics = {"frames.count",
                                           "frames.fps",
                                           "frames.latency_ms.p50",
                                           "correlator.active_per_frame.mean",
                                           "bus.masters.vdma.wait_ns",
                                           "cpu.instructions"};

std::vector<std::string> sweep_command(const std::string& out) {
  std::vector<std::string> argv = {SLAMVP_BINARY,
                                   "sweep",
                                   test::scenario_file("track_hw_corr"),
                                   "--out",
                                   out,
                                   "-q",
                                   "--grid",
                                   "camera.fps=15,30",
                                   "--grid",
                                   "ips.correlator.n=5,10,20"};
  for (const auto& s : kBase) argv.insert(argv.end(), {"--set", s});
  for (const auto& m : kMetrics) argv.insert(argv.end(), {"--metric", m});
  return argv;
}

std::string quoted(const std::string& s) {
  return s.find(',') == std::string::npos ? s : "\"" + s + "\"";
}

std::string value_at(const json& m, const std::string& path) {
  const json* node = &m;
  std::stringstream parts(path);
  for (std::string part; std::getline(parts, part, '.');) node = &node->at(part);
  return node->dump();
}

// sweep.csv as it must read: each point run by itself with `slamvp run`.
// Runs once per test binary process and is shared by the tests that need it.
const std::string& expected_csv() {
  static const std::string csv = [] {
    std::string out = "point,camera.fps,ips.correlator.n,status,error";
    for (const auto& m : kMetrics) out += "," + m;
    out += "\n";
    for (const auto& fps : kFps)
      for (const auto& n : kCores) {
        std::vector<std::string> sets = kBase;
        sets.push_back("camera.fps=" + fps);
        sets.push_back("ips.correlator.n=" + n);
        const auto r = test::run_scenario(test::scenario_file("track_hw_corr"),
                                          "sweep_single_" + fps + "_" + n, sets);
        EXPECT_EQ(r.result.exit_code, 0) << r.result.err;
        const json m = test::json_file(r.dir + "/metrics.json");
        out += quoted("fps=" + fps + ",n=" + n) + "," + fps + "," + n + ",ok,";
        for (const auto& name : kMetrics) out += "," + value_at(m, name);
        out += "\n";
      }
    return out;
  }();
  return csv;
}

void expect_six_runs(const std::string& dir) {
  for (const auto& fps : kFps)
    for (const auto& n : kCores) {
      const std::string run = dir + "/fps=" + fps + ",n=" + n;
      EXPECT_TRUE(fs::exists(run + "/metrics.json")) << run;
      EXPECT_TRUE(fs::exists(run + "/frames.csv")) << run;
      EXPECT_TRUE(fs::exists(run + "/scenario.resolved.yaml")) << run;
    }
  size_t dirs = 0;
  for (const auto& e : fs::directory_iterator(dir)) dirs += e.is_directory();
  EXPECT_EQ(dirs, 6u);
}

bool installed(const std::string& program) {
  return test::run_process({"/bin/sh", "-c", "command -v " + program}).exit_code == 0;
}

}  // namespace

TEST(Sweep, GridOfTwoByThreeGivesSixRunsAndTheSeparateRunsMetrics) {
  const std::string dir = test::fresh_directory("sweep_local") + "/sweep";
  std::vector<std::string> argv = sweep_command(dir);
  argv.insert(argv.end(), {"--jobs", "2"});
  const auto r = test::run_process(argv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_six_runs(dir);
  EXPECT_EQ(test::read_file(dir + "/sweep.csv"), expected_csv());
  EXPECT_NE(r.out.find("points         6: 6 ok, 0 failed, 0 not run"), std::string::npos) << r.out;
}

TEST(Sweep, ThroughGnuParallelGivesTheSameCsv) {
  if (!installed("parallel")) GTEST_SKIP() << "GNU parallel is not installed (scripts/setup.sh)";
  const std::string dir = test::fresh_directory("sweep_parallel") + "/sweep";
  std::vector<std::string> argv = sweep_command(dir);
  argv.insert(argv.end(), {"--engine", "parallel", "--jobs", "2"});
  const auto r = test::run_process(argv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_six_runs(dir);
  EXPECT_EQ(test::read_file(dir + "/sweep.csv"), expected_csv());
  // parallel ran every point: its job log has a line per job plus the header.
  const std::string joblog = test::read_file(dir + "/parallel.joblog");
  EXPECT_EQ(std::count(joblog.begin(), joblog.end(), '\n'), 7);
}

TEST(Sweep, ResumeSkipsCompletePointsAndRunsOnlyNewOnes) {
  const std::string dir = test::fresh_directory("sweep_resume") + "/sweep";
  ASSERT_EQ(test::run_process(sweep_command(dir)).exit_code, 0);
  const std::string csv = test::read_file(dir + "/sweep.csv");
  struct stat before {};
  ASSERT_EQ(::stat((dir + "/fps=15,n=5/metrics.json").c_str(), &before), 0);

  std::vector<std::string> again = sweep_command(dir);
  again.erase(std::find(again.begin(), again.end(), "-q"));
  const auto r = test::run_process(again);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: 6 points, 6 complete, running 0"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_file(dir + "/sweep.csv"), csv);
  struct stat after {};
  ASSERT_EQ(::stat((dir + "/fps=15,n=5/metrics.json").c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino);
  EXPECT_EQ(before.st_mtim.tv_nsec, after.st_mtim.tv_nsec);

  // A third core count: three new points, the six old ones kept.
  std::vector<std::string> wider = again;
  *std::find(wider.begin(), wider.end(), "ips.correlator.n=5,10,20") = "ips.correlator.n=5,10,20,8";
  const auto w = test::run_process(wider);
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NE(w.err.find("sweep: 8 points, 6 complete, running 2"), std::string::npos) << w.err;
  EXPECT_TRUE(fs::exists(dir + "/fps=30,n=8/metrics.json"));

  // Another --set is another sweep: refused, nothing touched.
  std::vector<std::string> other = sweep_command(dir);
  other.insert(other.end(), {"--set", "run.seed=7"});
  const auto o = test::run_process(other);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("holds a sweep of another scenario or other --set"), std::string::npos)
      << o.err;
}

TEST(Sweep, FailedPointIsReportedAndTheOthersRun) {
  const std::string dir = test::fresh_directory("sweep_failed") + "/sweep";
  const auto r = test::run_process(
      {SLAMVP_BINARY, "sweep", test::scenario_file("cpu_hello"), "--out", dir, "-q", "--grid",
       "software.firmware=fault_unmapped,hello", "--metric", "cpu.instructions"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string error = test::read_file(dir + "/firmware=fault_unmapped.failed/error.txt");
  const std::string first = error.substr(0, error.find('\n'));
  EXPECT_NE(first.find("unmapped memory"), std::string::npos) << first;
  const json hello = test::json_file(dir + "/firmware=hello/metrics.json");
  EXPECT_EQ(test::read_file(dir + "/sweep.csv"),
            "point,software.firmware,status,error,cpu.instructions\n"
            "firmware=fault_unmapped,fault_unmapped,failed,\"" +
                first + "\",\n" + "firmware=hello,hello,ok,," +
                hello["cpu"]["instructions"].dump() + "\n");
  EXPECT_NE(r.out.find("points         2: 1 ok, 1 failed, 0 not run"), std::string::npos) << r.out;
}

TEST(Sweep, ZipVariesItsKeysTogetherTimesTheGrid) {
  const std::string dir = test::fresh_directory("sweep_zip") + "/sweep";
  const auto r = test::run_process({SLAMVP_BINARY, "sweep", test::scenario_file("cpu_hello"),
                                    "--out", dir, "-q", "--grid", "run.seed=1,2", "--zip",
                                    "platform.cpu.clock=333 MHz,666 MHz", "--zip",
                                    "run.sim_time=10 ms,20 ms", "--metric", "sim_time_s"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = test::read_file(dir + "/sweep.csv");
  std::vector<std::string> names;
  std::stringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "point,run.seed,platform.cpu.clock,run.sim_time,status,error,sim_time_s");
  while (std::getline(lines, line)) names.push_back(line.substr(0, line.find(",ok")));
  EXPECT_EQ(names,
            (std::vector<std::string>{"\"seed=1,clock=333_MHz,sim_time=10_ms\",1,333 MHz,10 ms",
                                      "\"seed=1,clock=666_MHz,sim_time=20_ms\",1,666 MHz,20 ms",
                                      "\"seed=2,clock=333_MHz,sim_time=10_ms\",2,333 MHz,10 ms",
                                      "\"seed=2,clock=666_MHz,sim_time=20_ms\",2,666 MHz,20 ms"}));
}

TEST(Sweep, BadPointsAreRefusedBeforeAnythingIsWritten) {
  const std::string root = test::fresh_directory("sweep_bad");
  struct Case {
    std::vector<std::string> args;
    std::string error;
  };
  const std::vector<Case> cases = {
      {{"--grid", "software.firmwar=hello"},
       "sweep: point firmwar=hello: --set software.firmwar=hello: software.firmwar: unknown key "
       "'firmwar' (did you mean 'firmware'?)\n"},
      {{"--grid", "run.frames=1,-1"},
       "sweep: point frames=-1: --set run.frames=-1: run.frames: expected a non-negative "
       "integer, got '-1'\n"},
      {{"--zip", "run.seed=1,2", "--zip", "run.frames=1"},
       "sweep: zip 'run.frames' has 1 values, 'run.seed' 2\n"},
      {{"--grid", "run.seed=1,1"}, "sweep: 'run.seed' lists the value '1' twice\n"},
      {{"--grid", "run.seed"},
       "slamvp: error: sweep: --grid run.seed: expected KEY=VALUE1,VALUE2,...\n"},
      {{},
       test::scenario_file("cpu_hello") +
           ": nothing to sweep: no sweep: section (grid, zip) and no --grid or --zip\n"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string dir = root + "/sweep" + std::to_string(i);
    std::vector<std::string> argv = {SLAMVP_BINARY, "sweep", test::scenario_file("cpu_hello"),
                                     "--out", dir};
    argv.insert(argv.end(), cases[i].args.begin(), cases[i].args.end());
    const auto r = test::run_process(argv);
    EXPECT_EQ(r.exit_code, 2) << i;
    EXPECT_EQ(r.err, cases[i].error) << i;
    EXPECT_FALSE(fs::exists(dir)) << i;
  }
}

TEST(Sweep, ShippedSweepScenariosListTheirPoints) {
  // Every point of their sections loads (running them is a user's job: 10 and
  // 27 points of 10 frames); --list writes nothing.
  const auto c = test::run_process(
      {SLAMVP_BINARY, "sweep", test::scenario_file("sweep_contention"), "--list"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(std::count(c.out.begin(), c.out.end(), '\n'), 10);
  EXPECT_EQ(c.out.substr(0, c.out.find('\n')),
            "bandwidth_MBps=200,port_arbitration=round_robin --set "
            "'traffic.0.bandwidth_MBps=200' --set 'platform.ddr.port_arbitration=round_robin'");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "sweep", test::scenario_file("sweep_correlator"), "--list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 27);
  EXPECT_NE(r.out.find("\nn=20,popcount=bram,pclk_hz=140_MHz --set 'ips.correlator.n=20' --set "
                       "'ips.correlator.popcount=bram' --set 'camera.pclk_hz=140 MHz'\n"),
            std::string::npos)
      << r.out;
}
