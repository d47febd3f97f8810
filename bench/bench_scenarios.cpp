// The scenario benchmark: each scenario run by `slamvp run` as a user runs it,
// `--repeat` times (default 3) as written and with tracing and protocol checks
// off; the median of each figure. Real-time factor and host MIPS are the run's
// own (metrics.json host), kernel delta cycles per wall second stand for the
// event rate, peak RSS is the child's (wait4), process s the spawn to exit
// (start-up and output writing included). Prints a Markdown table.
//   slamvp_bench_scenarios [--repeat N] [--mode written|quiet|both] [--slamvp BINARY]
//                          [SCENARIO ...]
// (--slamvp: another build's binary, e.g. the commit before a change.)
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kScenarios = {
    "default",           "features_hw", "track_hw_corr",    "track_sw_corr",
    "camera_contention", "cpu_compute", "slam_ekf_hw_corr", "slam_ekf_paper"};

struct Sample {
  double sim_s = 0, wall_s = 0, rtf = 0, mips = 0, deltas_per_s = 0, rss_mb = 0;
  double process_s = 0;  // spawn to exit: the run as its user waits for it, start-up included
};

struct Outcome {
  bool ok = false;
  std::string error;
  Sample sample;
};

Outcome run_once(const std::string& slamvp, const std::string& scenario,
                 const std::vector<std::string>& sets, const fs::path& out) {
  fs::remove_all(out);
  fs::remove_all(out.string() + ".failed");
  std::vector<std::string> argv = {slamvp, "run", scenario, "--out", out.string(), "-q"};
  for (const auto& s : sets) argv.insert(argv.end(), {"--set", s});
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = out.string() + ".log";
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const auto spawned = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  Outcome o;
  if (rc != 0) {
    o.error = slamvp + ": " + std::strerror(rc);
    return o;
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  const double process_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - spawned).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    std::string said = text.str();
    while (!said.empty() && said.back() == '\n') said.pop_back();
    o.error = "exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ": " +
              said.substr(said.rfind('\n') == std::string::npos ? 0 : said.rfind('\n') + 1);
    return o;
  }
  std::ifstream in(out / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  const auto& host = m.at("host");
  o.sample.sim_s = m.at("sim_time_s").get<double>();
  o.sample.wall_s = host.at("wall_time_s").get<double>();
  o.sample.rtf = host.value("realtime_factor", 0.0);
  o.sample.mips = host["host_mips"].is_number() ? host["host_mips"].get<double>() : -1.0;
  o.sample.deltas_per_s =
      host.contains("delta_cycles") ? host["delta_cycles"].get<double>() / o.sample.wall_s : 0.0;
  o.sample.rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  o.sample.process_s = process_s;
  o.ok = true;
  return o;
}

std::string mips_text(double mips) {
  char buf[32];
  std::snprintf(buf, sizeof buf, mips >= 10 ? "%.0f" : "%.2f", mips);
  return buf;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  std::string mode = "both";
  std::vector<std::string> scenarios;
  std::string slamvp = SLAMVP_BINARY;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--slamvp" && i + 1 < argc) {
      slamvp = argv[++i];
    } else if (a == "--mode" && i + 1 < argc) {
      mode = argv[++i];
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "usage: %s [--repeat N] [--mode written|quiet|both] [--slamvp BINARY] "
          "[SCENARIO ...]\n",
          argv[0]);
      return 0;
    } else {
      scenarios.push_back(a);
    }
  }
  if (mode != "written" && mode != "quiet" && mode != "both") {
    std::fprintf(stderr, "--mode %s: written, quiet or both\n", mode.c_str());
    return 2;
  }
  if (scenarios.empty()) scenarios = kScenarios;
  const fs::path scratch =
      fs::temp_directory_path() / ("slamvp-bench-" + std::to_string(::getpid()));
  fs::create_directories(scratch);

  std::printf(
      "| scenario | mode | simulated s | wall s | real-time factor | process s | host MIPS | "
      "Mdeltas/s | peak RSS MB |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  int status = 0;
  for (const auto& name : scenarios) {
    const std::string file = name.find('/') != std::string::npos
                                 ? name
                                 : std::string(SLAMVP_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
    struct Mode {
      const char* label;
      std::vector<std::string> sets;
    };
    std::vector<Mode> modes;
    if (mode != "quiet") modes.push_back({"as written", {}});
    if (mode != "written")
      modes.push_back(
          {"trace, checks off", {"run.trace.categories=[]", "run.protocol_checks=false"}});
    for (const auto& m : modes) {
      std::vector<Sample> samples;
      std::string error;
      for (int r = 0; r < repeat && error.empty(); ++r) {
        const Outcome o = run_once(slamvp, file, m.sets, scratch / "run");
        if (o.ok)
          samples.push_back(o.sample);
        else
          error = o.error;
      }
      if (!error.empty()) {
        std::printf("| %s | %s | failed: %s ||||||| \n", name.c_str(), m.label, error.c_str());
        status = 1;
        continue;
      }
      auto pick = [&](double Sample::*field) {
        std::vector<double> v;
        for (const auto& s : samples) v.push_back(s.*field);
        return median(v);
      };
      const double mips = pick(&Sample::mips);
      std::printf("| %s | %s | %.3f | %.2f | %.3f | %.2f | %s | %.2f | %.0f |\n", name.c_str(),
                  m.label, pick(&Sample::sim_s), pick(&Sample::wall_s), pick(&Sample::rtf),
                  pick(&Sample::process_s), mips >= 0 ? mips_text(mips).c_str() : "-",
                  pick(&Sample::deltas_per_s) * 1e-6, pick(&Sample::rss_mb));
      std::fflush(stdout);
    }
  }
  fs::remove_all(scratch);
  return status;
}
