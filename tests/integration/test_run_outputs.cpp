// `slamvp run` end to end: the run directory contract of DESIGN.md, the
// trace structure, determinism, and what failed or interrupted runs leave.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>
#include <vector>

#include "tests/support/gzip.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kDefault = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/platform_traffic.yaml";
const char* kRunFiles[] = {"metrics.json", "frames.csv", "trace.json", "console.log",
                           "scenario.resolved.yaml"};

test::ProcessResult run_default(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv{SLAMVP_BINARY, "run", kDefault, "--out", out};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return test::run_process(argv);
}

json read_json(const std::string& path) {
  return json::parse(test::read_file(path));
}

}  // namespace

TEST(RunOutputs, DefaultRunWritesEveryFileAndPrintsItsDirectory) {
  const std::string dir = test::fresh_directory("run-default");
  const auto r = run_default(dir + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The directory first, then the summary (tests/integration/test_run_summary.cpp).
  EXPECT_EQ(r.out.rfind("run directory: " + dir + "/run\nrun            platform_traffic: ok", 0),
            0u)
      << r.out;
  EXPECT_TRUE(r.err.empty()) << "stderr is not a terminal, so no progress line: " << r.err;
  for (const char* f : kRunFiles) EXPECT_TRUE(fs::is_regular_file(dir + "/run/" + f)) << f;
  EXPECT_FALSE(fs::exists(dir + "/run.partial"));
}

TEST(RunOutputs, WithoutOutANewNumberedDirectoryUnderRuns) {
  const std::string dir = test::fresh_directory("run-numbered");
  const auto first =
      test::run_process({SLAMVP_BINARY, "run", kDefault, "--set", "run.frames=1"}, dir);
  const auto second =
      test::run_process({SLAMVP_BINARY, "run", kDefault, "--set", "run.frames=1"}, dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(first.out.rfind("run directory: runs/platform_traffic-001\n", 0), 0u) << first.out;
  EXPECT_EQ(second.out.rfind("run directory: runs/platform_traffic-002\n", 0), 0u) << second.out;
  EXPECT_TRUE(fs::is_regular_file(dir + "/runs/platform_traffic-002/metrics.json"));
}

TEST(RunOutputs, MetricsFollowTheContract) {
  const std::string dir = test::fresh_directory("run-metrics");
  ASSERT_EQ(run_default(dir + "/run").exit_code, 0);
  const json m = read_json(dir + "/run/metrics.json");
  EXPECT_EQ(m["scenario"], "platform_traffic");
  EXPECT_EQ(m["seed"], 1);
  EXPECT_EQ(m["status"], "ok");
  EXPECT_EQ(m["end_reason"], "frames");
  EXPECT_EQ(m["frames"]["count"], 3);
  // Three VGA frames: done when frame 2 is read out at pixel-clock edge
  // 2 * 420000 + 383840 = 1223840, i.e. round(1223840e12 / 25175000) ps.
  EXPECT_DOUBLE_EQ(m["sim_time_s"].get<double>(), 48'613'306'852e-12);
  for (const char* k : {"mean", "p50", "p99", "max"})
    EXPECT_TRUE(m["frames"]["latency_ms"][k].is_number()) << k;
  for (const char* master : {"video_writer", "cpu_reader"}) {
    const json& b = m["bus"]["masters"][master];
    for (const char* k : {"bytes", "transactions", "bandwidth_MBps", "wait_ns"})
      EXPECT_TRUE(b[k].is_number()) << k;
    for (const char* k : {"p50", "p99", "max"}) EXPECT_TRUE(b["latency_ns"][k].is_number()) << k;
    EXPECT_GT(b["transactions"].get<int>(), 1000);
  }
  // The writer hits its target: 36.9 MB/s.
  EXPECT_NEAR(m["bus"]["masters"]["video_writer"]["bandwidth_MBps"].get<double>(), 36.9, 0.05);
  for (const char* k : {"bytes", "bandwidth_MBps", "utilization"})
    EXPECT_TRUE(m["ddr"][k].is_number()) << k;
  EXPECT_TRUE(m["ddr"].contains("row_hit_rate"));
  EXPECT_EQ(m["ddr"]["bytes"].get<uint64_t>(),
            m["bus"]["masters"]["video_writer"]["bytes"].get<uint64_t>() +
                m["bus"]["masters"]["cpu_reader"]["bytes"].get<uint64_t>());

  // Host-dependent figures live under "host" and nowhere else.
  for (const char* k : {"wall_time_s", "realtime_factor", "host_mips"})
    EXPECT_TRUE(m["host"].contains(k)) << k;
  std::function<void(const json&, const std::string&)> no_host_keys = [&](const json& j,
                                                                          const std::string& at) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (at.empty() && it.key() == "host") continue;
      for (const char* k : {"wall_time_s", "realtime_factor", "host_mips"})
        EXPECT_NE(it.key(), k) << at;
      if (it->is_object()) no_host_keys(*it, at + "." + it.key());
    }
  };
  no_host_keys(m, "");
}

TEST(RunOutputs, FramesCsvHasTheHeaderAndHandDerivedTimes) {
  const std::string dir = test::fresh_directory("run-frames");
  ASSERT_EQ(run_default(dir + "/run").exit_code, 0);
  EXPECT_EQ(test::read_file(dir + "/run/frames.csv"),
            "frame,t_start_ns,t_end_ns,t_done_ns,latency_ns\n"
            "0,0.000,15246871.897,15246871.897,15246871.897\n"
            "1,16683217.478,31930089.374,31930089.374,15246871.896\n"
            "2,33366434.955,48613306.852,48613306.852,15246871.897\n");
}

TEST(RunOutputs, TraceIsChromeTraceEventJsonWithMetadataSlicesAndCounters) {
  const std::string dir = test::fresh_directory("run-trace");
  ASSERT_EQ(run_default(dir + "/run").exit_code, 0);
  const json t = read_json(dir + "/run/trace.json");
  ASSERT_TRUE(t.contains("traceEvents"));
  ASSERT_TRUE(t["traceEvents"].is_array());

  std::set<std::pair<int, int>> named_threads;
  std::set<int> named_processes;
  std::set<std::string> process_names, thread_names;
  size_t slices = 0, counters = 0;
  std::set<std::string> categories;
  for (const json& e : t["traceEvents"]) {
    const std::string ph = e.at("ph");
    ASSERT_TRUE(e.at("pid").is_number_integer());
    if (ph == "M") {
      if (e["name"] == "process_name") {
        named_processes.insert(e["pid"].get<int>());
        process_names.insert(e["args"]["name"].get<std::string>());
      } else if (e["name"] == "thread_name") {
        named_threads.insert({e["pid"].get<int>(), e["tid"].get<int>()});
        thread_names.insert(e["args"]["name"].get<std::string>());
      }
      continue;
    }
    ASSERT_TRUE(e.at("ts").is_number()) << e.dump();
    EXPECT_GE(e["ts"].get<double>(), 0.0);
    categories.insert(e.at("cat").get<std::string>());
    if (ph == "X") {
      ++slices;
      EXPECT_GE(e.at("dur").get<double>(), 0.0);
      // Every slice sits on a named track.
      EXPECT_TRUE(named_threads.count({e["pid"].get<int>(), e.at("tid").get<int>()})) << e.dump();
    } else if (ph == "C") {
      ++counters;
      EXPECT_TRUE(named_processes.count(e["pid"].get<int>()));
      EXPECT_TRUE(e.at("args").is_object());
    }
  }
  EXPECT_GT(slices, 1000u);
  EXPECT_GT(counters, 10u);
  for (const char* p : {"camera", "ddr", "traffic", "frames"})
    EXPECT_TRUE(process_names.count(p)) << p;
  for (const char* th : {"video_writer", "cpu_reader", "data bus"})
    EXPECT_TRUE(thread_names.count(th)) << th;
  EXPECT_EQ(categories, (std::set<std::string>{"bus", "mem", "camera", "frames"}));
}

TEST(RunOutputs, TraceCategoriesSelectWhatIsRecorded) {
  const std::string dir = test::fresh_directory("run-trace-off");
  ASSERT_EQ(run_default(dir + "/none", {"--set", "run.trace.categories=[]"}).exit_code, 0);
  ASSERT_EQ(run_default(dir + "/camera", {"--set", "run.trace.categories=[camera]"}).exit_code, 0);
  const json none = read_json(dir + "/none/trace.json"),
             camera = read_json(dir + "/camera/trace.json");
  EXPECT_FALSE(none["traceEvents"].empty());
  for (const json& e : none["traceEvents"]) EXPECT_EQ(e["ph"], "M");
  size_t frame_slices = 0, line_slices = 0;
  for (const json& e : camera["traceEvents"]) {
    if (e["ph"] == "M") continue;
    EXPECT_EQ(e["cat"], "camera");
    const std::string name = e["name"];
    frame_slices += name.rfind("frame ", 0) == 0;
    line_slices += name.rfind("line ", 0) == 0;
  }
  EXPECT_EQ(frame_slices, 3u);        // run.frames
  EXPECT_EQ(line_slices, 3u * 480u);  // every active line of them
}

TEST(RunOutputs, SameScenarioAndSeedGiveByteIdenticalRuns) {
  const std::string dir = test::fresh_directory("run-determinism");
  ASSERT_EQ(run_default(dir + "/a").exit_code, 0);
  ASSERT_EQ(run_default(dir + "/b").exit_code, 0);
  ASSERT_EQ(run_default(dir + "/seed2", {"--set", "run.seed=2"}).exit_code, 0);
  for (const char* f : kRunFiles) {
    const std::string a = test::read_file(dir + "/a/" + f), b = test::read_file(dir + "/b/" + f);
    if (std::string(f) == "metrics.json") {
      json ja = json::parse(a), jb = json::parse(b);
      ja.erase("host");
      jb.erase("host");
      EXPECT_EQ(ja.dump(2), jb.dump(2));
    } else {
      EXPECT_TRUE(a == b) << f << " differs between two runs of the same scenario";
    }
  }
  // The comparison can fail: another seed moves the random reader's addresses.
  EXPECT_NE(test::read_file(dir + "/a/trace.json"), test::read_file(dir + "/seed2/trace.json"));
}

TEST(RunOutputs, SimTimeEndsTheRun) {
  const std::string dir = test::fresh_directory("run-simtime");
  ASSERT_EQ(
      run_default(dir + "/run", {"--set", "run.frames=0", "--set", "run.sim_time=20ms"}).exit_code,
      0);
  const json m = read_json(dir + "/run/metrics.json");
  EXPECT_EQ(m["end_reason"], "sim_time");
  EXPECT_DOUBLE_EQ(m["sim_time_s"].get<double>(), 0.02);
  EXPECT_EQ(m["frames"]["count"], 1);  // frame 1 starts at 16.68 ms, ends at 31.93 ms
  EXPECT_EQ(m["frames"]["started"], 2);
  EXPECT_TRUE(m["frames"]["fps"].is_null());
  // The unfinished frame's row is there with empty cells.
  EXPECT_NE(test::read_file(dir + "/run/frames.csv").find("\n1,16683217.478,,,\n"),
            std::string::npos);
}

TEST(RunOutputs, ExistingOutputDirectoryIsRefused) {
  const std::string dir = test::fresh_directory("run-exists");
  fs::create_directory(dir + "/run");
  const auto r = run_default(dir + "/run");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/run: output directory already exists"), std::string::npos) << r.err;
}

TEST(RunOutputs, CheckPrintsTheResolvedScenarioThatRunsWrite) {
  const std::string dir = test::fresh_directory("run-check");
  const auto r = test::run_process({SLAMVP_BINARY, "check", kDefault, "--set", "run.seed=5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(run_default(dir + "/run", {"--set", "run.seed=5"}).exit_code, 0);
  EXPECT_EQ(r.out, test::read_file(dir + "/run/scenario.resolved.yaml"));
  EXPECT_NE(r.out.find("seed: 5"), std::string::npos);
  EXPECT_NE(r.out.find("counter_window: 100 us"), std::string::npos);
  // The resolved scenario runs as it is and resolves to itself.
  test::write_file(dir + "/platform_traffic.yaml", r.out);
  const auto again = test::run_process({SLAMVP_BINARY, "check", dir + "/platform_traffic.yaml"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
}

namespace {
// Starts a long run into `out` (stdout and stderr to /dev/null) and waits
// until it is simulating; returns its pid.
pid_t start_long_run(const std::string& out) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    ::execl(SLAMVP_BINARY, SLAMVP_BINARY, "run", kDefault.c_str(), "--out", out.c_str(), "--set",
            "run.frames=100000", "--set", "run.trace.categories=[]", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until it is simulating (its trace file exists).
  for (int i = 0; i < 500 && !fs::exists(out + ".partial/trace.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return pid;
}
}  // namespace

TEST(RunOutputs, InterruptedRunLeavesOnlyAFailedDirectory) {
  // INT and TERM, and also HUP, QUIT and PIPE, which would otherwise leave
  // DIR.partial without error.txt or kill the run without a word.
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) {
    SCOPED_TRACE(strsignal(sig));
    const std::string dir = test::fresh_directory("run-interrupt-" + std::to_string(sig));
    const std::string out = dir + "/run";
    const pid_t pid = start_long_run(out);
    ::kill(pid, sig);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".partial"));
    EXPECT_FALSE(fs::exists(out + ".lock"));
    ASSERT_TRUE(fs::exists(out + ".failed/error.txt"));
    EXPECT_NE(
        test::read_file(out + ".failed/error.txt")
            .find("interrupted by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")"),
        std::string::npos);
    const json m = read_json(out + ".failed/metrics.json");
    EXPECT_EQ(m["status"], "failed");
    // The trace of a failed run is still a complete JSON document.
    EXPECT_NO_THROW(read_json(out + ".failed/trace.json"));
  }
}

TEST(RunOutputs, ASecondRunIntoTheSameDirectoryRefusesBeforeTouchingIt) {
  // Two runs given the same --out would mix their files: the second refuses.
  const std::string dir = test::fresh_directory("run-concurrent");
  const std::string out = dir + "/run";
  const pid_t first = start_long_run(out);
  const auto second = test::run_process(
      {SLAMVP_BINARY, "run", kDefault, "--out", out, "-q", "--set", "run.frames=1"});
  EXPECT_EQ(second.exit_code, 2);
  EXPECT_EQ(second.err, "slamvp: error: " + out +
                            ": another run is writing this output directory (" + out +
                            ".lock is locked)\n");
  EXPECT_FALSE(fs::exists(out));
  // The first run, undisturbed, ends with all of its own outputs.
  ::kill(first, SIGINT);
  int status = 0;
  ::waitpid(first, &status, 0);
  EXPECT_NE(test::read_file(out + ".failed/error.txt").find("interrupted by signal 2"),
            std::string::npos);
  EXPECT_NO_THROW(read_json(out + ".failed/trace.json"));
  EXPECT_EQ(read_json(out + ".failed/metrics.json")["status"], "failed");
}

TEST(RunOutputs, TheOutPathIsTheDirectoryItNames) {
  // "--out DIR/" is DIR, not a hidden DIR/.failed; "--out ''" is an error,
  // not a run written under ./runs/ without a word.
  const std::string dir = test::fresh_directory("run-out-path");
  auto r = test::run_process({SLAMVP_BINARY, "run", kDefault, "--out", dir + "/run/", "-q", "--set",
                              "run.frames=1", "--set", "run.trace.categories=[]"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "run directory: " + dir + "/run\n");
  EXPECT_TRUE(fs::exists(dir + "/run/metrics.json"));
  r = test::run_process({SLAMVP_BINARY, "run", kDefault, "--out", "", "-q"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "slamvp: error: --out: an empty path names no directory\n");
  EXPECT_FALSE(fs::exists(dir + "/runs"));
}

TEST(RunOutputs, WhatAnEarlierRunLeftIsRemovedSayingSo) {
  // An existing X.partial or X.failed is never deleted without a word.
  const std::string dir = test::fresh_directory("run-leftovers");
  const std::string out = dir + "/run";
  fs::create_directories(out + ".partial");
  test::write_file(out + ".partial/frames.csv", "of a killed run\n");
  fs::create_directories(out + ".failed");
  auto r = test::run_process({SLAMVP_BINARY, "run", kDefault, "--out", out, "-q", "--set",
                              "run.frames=1", "--set", "run.trace.categories=[]"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("slamvp: removing " + out + ".partial, left by an interrupted run\n"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(out + ".failed"));  // a success leaves an earlier failure alone
  fs::remove_all(out);
  r = test::run_process({SLAMVP_BINARY, "run", kDefault, "--out", out, "-q", "--set",
                         "run.sim_time=1 us", "--set", "software.firmware=hello"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("slamvp: replacing " + out + ".failed of an earlier run\n"),
            std::string::npos)
      << r.err;
}

// run.trace.format: json.gz writes trace.json.gz instead of trace.json: the
// same trace once decompressed (Perfetto UI and slamvp-trace open it as it
// is), the same bytes from the same run, and much smaller.
TEST(RunOutputs, LongRunTraceFormatIsTheSameTraceGzipped) {
  const std::string dir = test::fresh_directory("run-trace-gz");
  const std::vector<std::string> set{"--set", "run.frames=3", "-q"};
  std::vector<std::string> gz = set;
  gz.insert(gz.end(), {"--set", "run.trace.format=json.gz"});
  ASSERT_EQ(run_default(dir + "/plain", set).exit_code, 0);
  const auto a = run_default(dir + "/gz-a", gz), b = run_default(dir + "/gz-b", gz);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_FALSE(fs::exists(dir + "/gz-a/trace.json"));
  const std::string plain = test::read_file(dir + "/plain/trace.json");
  ASSERT_FALSE(plain.empty());
  EXPECT_EQ(test::gunzip_file(dir + "/gz-a/trace.json.gz"), plain);
  EXPECT_EQ(test::read_file(dir + "/gz-a/trace.json.gz"),
            test::read_file(dir + "/gz-b/trace.json.gz"));
  EXPECT_LT(fs::file_size(dir + "/gz-a/trace.json.gz") * 5, plain.size());
}
