#include "sweep.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "vp/config/loader.h"
#include "vp/scenario/scenario.h"
#include "vp/top/run.h"
#include "vp/top/run_directory.h"

extern char** environ;

namespace vp {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// SIGINT/SIGTERM/SIGHUP: stop starting points, pass the signal to the running
// ones (each ends as an interrupted run: DIR.failed), write sweep.csv as it
// stands. A rerun resumes.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int sig) {
  g_interrupted = sig;
}

struct InterruptGuard {
  static constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
  InterruptGuard() {
    g_interrupted = 0;
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;  // no SA_RESTART: waitpid returns EINTR
    sigemptyset(&sa.sa_mask);
    for (int sig : kSignals) ::sigaction(sig, &sa, nullptr);
  }
  ~InterruptGuard() {
    for (int sig : kSignals) std::signal(sig, SIG_DFL);
  }
};

// sweep.csv's metrics when neither the section nor --metric names any.
const std::vector<std::string> kDefaultMetrics = {
    "frames.count",          "frames.skipped",        "frames.fps",
    "frames.latency_ms.p50", "frames.latency_ms.p99", "frames.period_ms.std",
    "ddr.bandwidth_MBps",    "ddr.utilization",       "cpu.idle_fraction"};

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes via a temporary and a rename: a reader never sees half a file.
void write_text(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.good()) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, p);
}

// FNV-1a: a stable fingerprint of the scenario file, to recognise the sweep on resume.
std::string fingerprint(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

fs::path self_executable() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("/proc/self/exe: cannot find the slamvp binary");
  return p;
}

// Starts argv with stdout and stderr into `log` (or inherited when empty).
pid_t spawn(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw BadInput(argv[0] + ": cannot start: " + std::strerror(rc));
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  bool passed_on = false;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
    if (g_interrupted && !passed_on) {
      ::kill(pid, static_cast<int>(g_interrupted));
      passed_on = true;
    }
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / program).c_str(), X_OK) == 0) return true;
  return false;
}

using Point = config::SweepPoint;

struct Sweep {
  fs::path dir;
  std::string scenario;  // absolute path
  std::vector<std::string> overrides, keys, metrics;
  std::vector<Point> points;
  std::string slamvp;  // the binary every point runs

  std::vector<std::string> command(const Point& p) const {
    std::vector<std::string> argv = {slamvp, "run", scenario, "--out", (dir / p.name).string(),
                                     "-q"};
    for (const auto& o : overrides) argv.insert(argv.end(), {"--set", o});
    for (const auto& [k, v] : p.values) argv.insert(argv.end(), {"--set", k + "=" + v});
    return argv;
  }
  fs::path log(const Point& p) const { return dir / (p.name + ".log"); }
  std::string shell_line(const Point& p) const {
    std::string line;
    for (const auto& a : command(p)) line += (line.empty() ? "" : " ") + shell_quote(a);
    return line + " > " + shell_quote(log(p).string()) + " 2>&1";
  }
};

json to_json(const Sweep& s, const std::string& scenario_fingerprint) {
  json points = json::array();
  for (const auto& p : s.points) {
    json values = json::array();
    for (const auto& [k, v] : p.values) values.push_back({k, v});
    points.push_back({{"name", p.name}, {"values", values}});
  }
  return {{"scenario", s.scenario},   {"scenario_fingerprint", scenario_fingerprint},
          {"overrides", s.overrides}, {"keys", s.keys},
          {"metrics", s.metrics},     {"slamvp", s.slamvp},
          {"points", points}};
}

Sweep from_json(const fs::path& dir, const json& j) {
  Sweep s;
  s.dir = dir;
  s.scenario = j.at("scenario");
  s.overrides = j.at("overrides").get<std::vector<std::string>>();
  s.keys = j.at("keys").get<std::vector<std::string>>();
  s.metrics = j.at("metrics").get<std::vector<std::string>>();
  s.slamvp = j.at("slamvp");
  for (const auto& p : j.at("points")) {
    Point point{p.at("name"), {}};
    for (const auto& kv : p.at("values")) point.values.emplace_back(kv.at(0), kv.at(1));
    s.points.push_back(std::move(point));
  }
  return s;
}

// A point's state as its run directory says (vp/top/run_directory.h): DIR
// complete, DIR.failed with error.txt, DIR.partial, or only the job's log.
struct Status {
  std::string status;  // ok | invalid | failed | running | not run
  std::string error;
};

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

std::string last_line(const std::string& text) {
  size_t end = text.find_last_not_of("\n\r ");
  if (end == std::string::npos) return {};
  size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end + 1 - (begin + 1));
}

Status status_of(const Sweep& s, const Point& p) {
  const fs::path run = s.dir / p.name;
  if (fs::is_directory(run) && fs::exists(run / "metrics.json")) return {"ok", ""};
  // A point whose values the scenario refuses (a pixel clock above a variant's fmax).
  if (fs::exists(s.dir / (p.name + ".invalid")))
    return {"invalid", first_line(read_text(s.dir / (p.name + ".invalid")))};
  const fs::path failed = s.dir / (p.name + ".failed");
  if (fs::is_directory(failed)) {
    std::string why = first_line(read_text(failed / "error.txt"));
    return {"failed", why.empty() ? "the run failed (" + failed.string() + ")" : why};
  }
  // DIR.partial: the run is writing (or was killed: the job's engine says which).
  if (fs::exists(s.dir / (p.name + ".partial"))) return {"running", ""};
  if (fs::exists(s.log(p))) {
    const std::string why = last_line(read_text(s.log(p)));
    // An empty log and no directory yet: the job has just started.
    return why.empty() ? Status{"running", ""} : Status{"failed", why};
  }
  return {"not run", ""};
}

// A metrics.json value by dotted path, as metrics.json writes it; empty when absent.
std::string metric(const json& m, const std::string& path) {
  const json* node = &m;
  std::stringstream parts(path);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!node->is_object() || !node->contains(part)) return {};
    node = &(*node)[part];
  }
  if (node->is_null()) return {};
  if (node->is_string()) return node->get<std::string>();
  return node->dump();
}

void plot(const Sweep& s, bool quiet) {
  const fs::path tool = fs::path(s.slamvp).parent_path() / "slamvp-trace";
  if (!fs::exists(tool)) {
    if (!quiet) std::fprintf(stderr, "sweep: no plots: %s not found\n", tool.c_str());
    return;
  }
  const fs::path log = s.dir / "plots.log";
  const int rc = wait_for(spawn({tool.string(), "plot", s.dir.string()}, log));
  if (rc != 0)
    std::fprintf(stderr, "sweep: warning: the plots failed (%s): %s\n", log.c_str(),
                 last_line(read_text(log)).c_str());
}

int collect(const Sweep& s, bool quiet) {
  std::string csv = "point";
  for (const auto& k : s.keys) csv += "," + csv_cell(k);
  csv += ",status,error";
  for (const auto& m : s.metrics) csv += "," + csv_cell(m);
  csv += "\n";
  std::map<std::string, int> counts;
  std::map<std::string, bool> metric_seen;
  std::vector<Status> statuses;  // read once: the table and the list below agree
  for (const auto& p : s.points) {
    const Status& st = statuses.emplace_back(status_of(s, p));
    ++counts[st.status];
    csv += csv_cell(p.name);
    for (const auto& [k, v] : p.values) csv += "," + csv_cell(v);
    csv += "," + st.status + "," + csv_cell(st.error);
    json m;
    if (st.status == "ok") {
      const fs::path file = s.dir / p.name / "metrics.json";
      try {
        m = json::parse(read_text(file));
      } catch (const json::exception& e) {
        throw std::runtime_error(file.string() + ": not JSON: " + e.what());
      }
    }
    for (const auto& name : s.metrics) {
      const std::string v = st.status == "ok" ? metric(m, name) : std::string();
      if (!v.empty()) metric_seen[name] = true;
      csv += "," + csv_cell(v);
    }
    csv += "\n";
  }
  write_text(s.dir / "sweep.csv", csv);
  if (counts["ok"] > 0)
    for (const auto& name : s.metrics)
      if (!metric_seen[name])
        std::fprintf(stderr, "sweep: warning: metric '%s' is in no point's metrics.json\n",
                     name.c_str());
  plot(s, quiet);
  std::printf("sweep directory: %s\n", s.dir.c_str());
  std::printf("points         %zu: %d ok, %d failed, %d not run", s.points.size(), counts["ok"],
              counts["failed"], counts["not run"]);
  if (counts["invalid"] > 0) std::printf(", %d invalid", counts["invalid"]);
  if (counts["running"] > 0) std::printf(", %d running", counts["running"]);
  std::printf("\n");
  for (size_t i = 0; i < s.points.size(); ++i) {
    const Status& st = statuses[i];
    if (st.status == "failed" || st.status == "invalid")
      std::printf("%-15s%s: %s\n", st.status.c_str(), s.points[i].name.c_str(), st.error.c_str());
  }
  return counts["ok"] == static_cast<int>(s.points.size()) ? kExitOk : kExitRunFailed;
}

fs::path default_directory(const std::string& scenario_name) {
  for (int n = 1; n < 100000; ++n) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "-sweep-%03d", n);
    fs::path p = fs::path("runs") / (scenario_name + buf);
    if (!fs::exists(p)) return p;
  }
  throw BadInput("runs/: no free sweep directory name");
}

void run_local(const Sweep& s, const std::vector<const Point*>& pending, unsigned jobs) {
  std::map<pid_t, const Point*> running;
  size_t next = 0;
  bool passed_on = false;
  while ((next < pending.size() && !g_interrupted) || !running.empty()) {
    while (next < pending.size() && running.size() < jobs && !g_interrupted) {
      const Point* p = pending[next++];
      running[spawn(s.command(*p), s.log(*p))] = p;
    }
    if (g_interrupted && !passed_on) {
      for (const auto& [pid, point] : running) ::kill(pid, static_cast<int>(g_interrupted));
      passed_on = true;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, 0);
    if (done < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("sweep: waitpid: ") + std::strerror(errno));
    }
    running.erase(done);
  }
}

void run_parallel(const Sweep& s, const std::vector<const Point*>& pending, unsigned jobs,
                  const std::vector<std::string>& sshlogins) {
  std::string lines;
  for (const Point* p : pending) lines += s.shell_line(*p) + "\n";
  const fs::path jobs_file = s.dir / "parallel-jobs.txt";
  write_text(jobs_file, lines);
  std::vector<std::string> argv = {"parallel", "--will-cite",
                                   "--jobs",   std::to_string(jobs),
                                   "--joblog", (s.dir / "parallel.joblog").string()};
  for (const auto& login : sshlogins) argv.insert(argv.end(), {"--sshlogin", login});
  argv.insert(argv.end(), {"--arg-file", jobs_file.string()});
  // Each line is a whole command; parallel's exit status counts failed jobs,
  // which sweep.csv reports point by point.
  wait_for(spawn(argv, s.dir / "parallel.log"));
}

// Returns the job id.
std::string run_slurm(const Sweep& s, const std::vector<const Point*>& pending,
                      const SweepOptions& o) {
  std::string lines;
  for (const Point* p : pending) lines += s.shell_line(*p) + "\n";
  const fs::path jobs_file = s.dir / "slurm-jobs.txt";
  write_text(jobs_file, lines);
  std::string array = "0-" + std::to_string(pending.size() - 1);
  if (o.jobs_given) array += "%" + std::to_string(o.jobs);
  const std::string script =
      "#!/bin/sh\n"
      "# One array task per pending point of the sweep; task i runs line i+1.\n"
      "#SBATCH --job-name=slamvp-sweep\n"
      "#SBATCH --output=" +
      (s.dir / "slurm-%A_%a.out").string() +
      "\n"
      "#SBATCH --array=" +
      array +
      "\n"
      "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " +
      shell_quote(jobs_file.string()) +
      ")\n"
      "exec /bin/sh -c \"$line\"\n";
  const fs::path script_file = s.dir / "slurm.sh";
  write_text(script_file, script);
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  if (o.wait) argv.push_back("--wait");
  argv.insert(argv.end(), o.sbatch_options.begin(), o.sbatch_options.end());
  argv.push_back(script_file.string());
  const fs::path out = s.dir / "sbatch.log";
  const int rc = wait_for(spawn(argv, out));
  const std::string said = read_text(out);
  const std::string id = first_line(said).substr(0, first_line(said).find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sweep: sbatch did not submit the job array (exit " +
                             std::to_string(rc) + "): " + last_line(said));
  return id;
}

}  // namespace

int run_sweep(const SweepOptions& o) {
  try {
    // The base scenario and its sweep, every point checked before anything is written.
    try {
      (void)config::load_scenario(o.scenario_file, o.overrides);
    } catch (const config::ScenarioError& e) {
      for (const auto& line : e.lines()) std::fprintf(stderr, "%s\n", line.c_str());
      return kExitBadInput;
    }
    config::SweepSpec spec = config::load_sweep(o.scenario_file);
    if (!o.grid.empty() || !o.zip.empty()) {
      spec.grid = o.grid;
      spec.zip = o.zip;
    }
    if (!o.metrics.empty()) spec.metrics = o.metrics;
    if (spec.metrics.empty()) spec.metrics = kDefaultMetrics;
    if (spec.empty())
      throw BadInput(o.scenario_file +
                     ": nothing to sweep: no sweep: section (grid, zip) and no --grid or --zip");
    const std::vector<config::SweepPoint> points = config::expand(spec);
    // Every point loaded first. One the scenario refuses is reported as
    // invalid and the others run; if every point is refused, the sweep
    // itself is wrong (a key that does not exist): bad input, nothing written.
    std::map<std::string, std::string> invalid;
    for (const auto& p : points) {
      std::vector<std::string> all = o.overrides;
      for (const auto& v : p.overrides()) all.push_back(v);
      try {
        (void)config::load_scenario(o.scenario_file, all);
      } catch (const config::ScenarioError& e) {
        std::string why;
        for (const auto& line : e.lines()) why += (why.empty() ? "" : "; ") + line;
        invalid[p.name] = why;
      }
    }
    if (invalid.size() == points.size())
      throw BadInput("sweep: point " + points.front().name + ": " + invalid[points.front().name] +
                     (points.size() > 1 ? " (and every other point is refused too)" : ""));
    if (o.list) {
      for (const auto& p : points) {
        std::printf("%s", p.name.c_str());
        for (const auto& v : p.overrides()) std::printf(" --set %s", shell_quote(v).c_str());
        if (invalid.count(p.name)) std::printf("  # invalid: %s", invalid[p.name].c_str());
        std::printf("\n");
      }
      return kExitOk;
    }

    Sweep s;
    s.scenario = fs::absolute(o.scenario_file).lexically_normal().string();
    s.overrides = o.overrides;
    s.keys = spec.keys();
    s.metrics = spec.metrics;
    s.slamvp = self_executable().string();
    s.points = points;
    const std::string scenario_print = fingerprint(read_text(o.scenario_file));
    s.dir = o.out.empty() ? default_directory(fs::path(o.scenario_file).stem().string())
                          : normalised_out_path(o.out);
    s.dir = fs::absolute(s.dir).lexically_normal();

    // Resume: the same scenario and --set may add points; anything else is another sweep.
    const fs::path record = s.dir / "sweep.json";
    if (fs::exists(record)) {
      const json old = json::parse(read_text(record));
      if (old.value("scenario", "") != s.scenario ||
          old.value("scenario_fingerprint", "") != scenario_print ||
          old.value("overrides", std::vector<std::string>{}) != s.overrides)
        throw BadInput(s.dir.string() + ": holds a sweep of another scenario or other --set (" +
                       record.string() + "); resume with the same ones or choose another --out");
    } else if (fs::exists(s.dir) && !fs::is_empty(s.dir)) {
      throw BadInput(s.dir.string() + ": exists and is not a sweep directory (no sweep.json)");
    }
    if (o.engine == "parallel" && !on_path("parallel"))
      throw BadInput(
          "--engine parallel: GNU parallel is not installed (scripts/setup.sh installs "
          "the Debian package parallel)");
    if (o.engine == "slurm" && !on_path("sbatch"))
      throw BadInput("--engine slurm: sbatch is not on PATH (Debian's slurm-wlm or slurm-client)");

    fs::create_directories(s.dir);
    write_text(record, to_json(s, scenario_print).dump(2) + "\n");

    for (const auto& p : s.points) {
      const fs::path mark = s.dir / (p.name + ".invalid");
      if (invalid.count(p.name))
        write_text(mark, invalid[p.name] + "\n");
      else
        fs::remove(mark);
    }
    std::vector<const Point*> pending;
    for (const auto& p : s.points) {
      const std::string st = status_of(s, p).status;
      if (st != "ok" && st != "invalid") pending.push_back(&p);
    }
    // A failed point runs again from nothing: its old log and DIR.failed go.
    for (const Point* p : pending) {
      fs::remove(s.log(*p));
      fs::remove_all(s.dir / (p->name + ".failed"));
    }
    const unsigned jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
    if (!o.quiet)
      std::fprintf(stderr,
                   "sweep: %zu points, %zu complete, %zu invalid, running %zu (%s, %u at a time)\n",
                   s.points.size(), s.points.size() - pending.size() - invalid.size(),
                   invalid.size(), pending.size(), o.engine.c_str(), jobs);
    InterruptGuard guard;
    if (!pending.empty()) {
      if (o.engine == "local") {
        run_local(s, pending, jobs);
      } else if (o.engine == "parallel") {
        run_parallel(s, pending, jobs, o.sshlogins);
      } else {
        const std::string id = run_slurm(s, pending, o);
        if (!o.wait) {
          std::printf(
              "sweep directory: %s\nslurm job %s: %zu array tasks submitted; when they "
              "are done: slamvp sweep --collect %s\n",
              s.dir.c_str(), id.c_str(), pending.size(), s.dir.c_str());
          return kExitOk;
        }
      }
    }
    const int code = collect(s, o.quiet);
    if (g_interrupted) {
      std::fprintf(stderr, "sweep: interrupted by signal %d (%s): run it again to resume\n",
                   static_cast<int>(g_interrupted), strsignal(static_cast<int>(g_interrupted)));
      return 128 + static_cast<int>(g_interrupted);
    }
    return code;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep: error: %s\n", e.what());
    return kExitRunFailed;
  }
}

int collect_sweep(const std::string& dir, bool quiet) {
  const fs::path record = fs::path(dir) / "sweep.json";
  try {
    if (!fs::exists(record)) {
      std::fprintf(stderr, "%s: not a sweep directory (no sweep.json)\n", dir.c_str());
      return kExitBadInput;
    }
    json j;
    try {
      j = json::parse(read_text(record));
      return collect(from_json(fs::absolute(dir).lexically_normal(), j), quiet);
    } catch (const json::exception& e) {
      std::fprintf(stderr, "%s: not a sweep record: %s\n", record.c_str(), e.what());
      return kExitBadInput;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep: error: %s\n", e.what());
    return kExitRunFailed;
  }
}

}  // namespace vp
