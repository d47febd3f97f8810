#include "run.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <opencv2/core/utils/logger.hpp>

#include "platform.h"
#include "run_directory.h"
#include "run_summary.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/frame_table.h"
#include "vp/kernel/report.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/scenario/scenario.h"

namespace vp {

namespace {

std::atomic<int> g_signal{0};
constexpr int kHandledSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};
extern "C" void on_signal(int sig) {
  g_signal = sig;
}

// Simulated time between checks for progress and interruption.
// (A function, not a global: an sc_time built during static initialisation
// would start the SystemC kernel before sc_main.)
sc_core::sc_time slice_length() {
  return sc_core::sc_time(100, sc_core::SC_US);
}

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The firmware ran to its exit and reported a failure (a non-zero exit code).
struct FirmwareFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  void update(double sim_s, uint64_t frames, uint64_t frame_limit, double wall_s,
              bool force = false) {
    if (!enabled_) return;
    if (!force && wall_s - last_ < 0.25) return;
    last_ = wall_s;
    char buf[160];
    std::snprintf(
        buf, sizeof buf, "\r\033[K[slamvp] sim %.3f ms  frames %llu%s%s  real-time factor %.3g",
        sim_s * 1e3, static_cast<unsigned long long>(frames), frame_limit ? "/" : "",
        frame_limit ? std::to_string(frame_limit).c_str() : "", wall_s > 0 ? sim_s / wall_s : 0.0);
    std::fputs(buf, stderr);
    shown_ = true;
  }
  void clear() {
    if (shown_) std::fputs("\r\033[K", stderr);
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  double last_ = -1;
};

std::string error_text(const sc_core::sc_report& r) {
  return std::string(r.get_msg_type()) + ": " + r.get_msg();
}

}  // namespace

int run_scenario(const Scenario& scenario, const RunOptions& options) {
  install_report_handler(options.quiet, false);
  // OpenCV's own log lines ("[ WARN:0@0.1] imread_(...)") would stand beside
  // the one-line errors; every failure OpenCV signals by a return value or an
  // exception is reported by us, naming the file.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  if (sc_core::sc_get_time_resolution() != sc_core::sc_time(1, sc_core::SC_PS)) {
    std::fprintf(stderr, "slamvp: error: SystemC time resolution is not 1 ps\n");
    return kExitRunFailed;
  }

  std::unique_ptr<RunDirectory> dir;
  try {
    dir = std::make_unique<RunDirectory>(options.out, scenario.name);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slamvp: error: %s\n", e.what());
    return kExitBadInput;
  }

  // These end the run as an interruption does: outputs so far in DIR.failed
  // with error.txt. SIGPIPE too: a closed stdout (--console | head -1) is
  // a reason to stop, not to die without a word.
  g_signal = 0;
  for (int sig : kHandledSignals) std::signal(sig, on_signal);
  struct RestoreSignals {
    ~RestoreSignals() {
      for (int sig : kHandledSignals) std::signal(sig, SIG_DFL);
    }
  } restore_signals;

  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };

  Tracer tracer;
  Waves waves;
  StatsRegistry stats;
  std::unique_ptr<FrameTable> frames;
  std::unique_ptr<Platform> platform;
  ProgressLine progress(options.progress && !options.quiet);
  std::string end_reason;
  nlohmann::json metrics;  // as metrics.json has them, for the summary

  auto write_outputs = [&](const std::string& status) {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    if (platform) platform->finish(now);
    tracer.close();
    waves.close();
    // Without a platform (its construction failed) the figures registered so
    // far belong to components already destroyed: report none.
    nlohmann::json m = platform ? stats.to_json() : nlohmann::json::object();
    m["scenario"] = scenario.name;
    m["seed"] = scenario.run.seed;
    m["status"] = status;
    m["end_reason"] = end_reason.empty() ? nullptr : nlohmann::json(end_reason);
    m["sim_time_s"] = now.to_seconds();
    if (frames) m["frames"] = frames->summary();
    const double wall = wall_seconds();
    m["host"] = {
        {"wall_time_s", wall},
        // The kernel's delta cycles: the scenario benchmark's event rate (per wall second).
        {"delta_cycles", static_cast<uint64_t>(sc_core::sc_delta_count())},
        {"realtime_factor",
         wall > 0 ? nlohmann::json(now.to_seconds() / wall) : nlohmann::json(nullptr)},
        {"host_mips",
         platform && platform->cpu && wall > 0
             ? nlohmann::json(static_cast<double>(platform->cpu->instructions()) / wall / 1e6)
             : nlohmann::json(nullptr)}};
    write_text_file(dir->file("metrics.json"), m.dump(2) + "\n");
    metrics = m;
    write_text_file(dir->file("frames.csv"),
                    frames ? frames->csv() : "frame,t_start_ns,t_end_ns\n");
    // The firmware's UART output (empty without a CPU).
    write_text_file(dir->file("console.log"), platform ? platform->console_text() : "");
    if (platform) platform->dump_symbols(dir->file("symbols"));
    if (platform) platform->finish_dumps();
  };

  try {
    write_text_file(dir->file("scenario.resolved.yaml"), config::resolved_yaml(scenario));
    const bool gzip_trace = scenario.run.trace.format == "json.gz";
    tracer.open(dir->file(gzip_trace ? "trace.json.gz" : "trace.json").string(),
                trace_category_mask(scenario.run.trace.categories),
                gzip_trace ? Tracer::Format::JsonGz : Tracer::Format::Json);
    frames = std::make_unique<FrameTable>(tracer);
    if (!scenario.run.vcd.empty()) waves.open(dir->file("waves.vcd").string(), scenario.run.vcd);
    platform = std::make_unique<Platform>("top", scenario, stats, tracer, *frames, options.console,
                                          dir->file("."), &waves);
    if (platform->gdb) platform->gdb->cancelled = [] { return g_signal.load() != 0; };

    const uint64_t frame_limit = scenario.run.frames;
    frames->on_done = [&](uint64_t, const sc_core::sc_time&) {
      if (frame_limit && frames->done_count() >= frame_limit && end_reason.empty()) {
        end_reason = "frames";
        sc_core::sc_stop();
      }
    };
    const bool time_limited = scenario.run.sim_time.ps != 0;
    const sc_core::sc_time limit = to_sc_time(scenario.run.sim_time);

    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // elaboration and time-0 deltas
    while (sc_core::sc_get_status() != sc_core::SC_STOPPED) {
      const sc_core::sc_time now = sc_core::sc_time_stamp();
      if (time_limited && now >= limit) {
        end_reason = "sim_time";
        break;
      }
      sc_core::sc_time slice = slice_length();
      if (time_limited && limit - now < slice) slice = limit - now;
      sc_core::sc_start(slice);
      if (platform->camera.source_exhausted() && frames->in_flight_count() == 0) {
        // A finite source has run out and each of its frames is done or skipped.
        end_reason = "source_end";
        break;
      }
      if (g_signal)
        throw Interrupted("interrupted by signal " + std::to_string(g_signal.load()) + " (" +
                          strsignal(g_signal.load()) + ") " + time_text(sc_core::sc_time_stamp()));
      progress.update(sc_core::sc_time_stamp().to_seconds(), frames->done_count(), frame_limit,
                      wall_seconds());
    }
    progress.clear();
    if (end_reason.empty()) end_reason = platform->stop_reason();
    if (end_reason == "sim_time" && platform->cpu && !platform->cpu->halted()) {
      throw std::runtime_error("slamvp/cpu: the firmware did not exit before run.sim_time (" +
                               format_duration(scenario.run.sim_time) + "); PC " +
                               format_hex(platform->cpu->pc()));
    }
    if (platform->cpu && platform->cpu->halted() && platform->cpu->exit_code() != 0) {
      // The firmware reported a failure: the outputs are whole, the run is not a pass.
      throw FirmwareFailed("slamvp/cpu: the firmware exited with code " +
                           std::to_string(platform->cpu->exit_code()) + " " +
                           time_text(sc_core::sc_time_stamp()));
    }
    write_outputs("ok");
    dir->commit();
  } catch (const std::exception& e) {
    progress.clear();
    std::string why = e.what();
    if (const auto* r = dynamic_cast<const sc_core::sc_report*>(&e)) why = error_text(*r);
    if (!dynamic_cast<const FirmwareFailed*>(&e)) end_reason = "error";
    try {
      write_outputs("failed");
    } catch (const std::exception&) {
      // The failure being reported matters more than the partial outputs.
    }
    const auto failed = dir->fail(why);
    std::fprintf(stderr, "slamvp: error: %s\nslamvp: partial outputs in %s\n", why.c_str(),
                 failed.c_str());
    return kExitRunFailed;
  }
  std::cout << "run directory: " << dir->final_path().string() << std::endl;
  if (!options.quiet) std::cout << format_run_summary(metrics) << std::flush;
  return kExitOk;
}

}  // namespace vp
