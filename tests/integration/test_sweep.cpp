// `slamvp sweep` as a user runs it: a 2 x 3 grid gives 6 run directories and a
// sweep.csv equal, cell for cell, to what 6 separate `slamvp run` calls'
// metrics.json say — with local processes, through GNU parallel and through a
// Slurm job array on a private single-node cluster (slurm_cluster below);
// resume, failed points, refusals.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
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
  EXPECT_NE(r.err.find("sweep: 6 points, 6 complete, 0 invalid, running 0"), std::string::npos)
      << r.err;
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
  EXPECT_NE(w.err.find("sweep: 8 points, 6 complete, 0 invalid, running 2"), std::string::npos)
      << w.err;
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

TEST(Sweep, InvalidPointIsReportedAndTheOthersRun) {
  // correlator_pclk runs at 150 MHz: above the bram variant's 140 MHz fmax.
  const std::string dir = test::fresh_directory("sweep_invalid") + "/sweep";
  const auto r = test::run_process({SLAMVP_BINARY, "sweep", test::scenario_file("correlator_pclk"),
                                    "--out", dir, "-q", "--grid",
                                    "ips.correlator.popcount=lut6,bram", "--metric", "sim_time_s"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string why = test::scenario_file("correlator_pclk") +
                          ":14:12: camera.pclk_hz: 150 MHz is above the correlator's fmax 140 MHz "
                          "(ips.correlator.popcount: bram); ips.correlator.allow_overclock makes "
                          "it a warning";
  const json lut6 = test::json_file(dir + "/popcount=lut6/metrics.json");
  EXPECT_EQ(test::read_file(dir + "/sweep.csv"),
            "point,ips.correlator.popcount,status,error,sim_time_s\n"
            "popcount=lut6,lut6,ok,," +
                lut6["sim_time_s"].dump() +
                "\n"
                "popcount=bram,bram,invalid," +
                why + ",\n");
  EXPECT_FALSE(fs::exists(dir + "/popcount=bram"));
  EXPECT_NE(r.out.find("points         2: 1 ok, 0 failed, 0 not run, 1 invalid\n"
                       "invalid        popcount=bram: " +
                       why + "\n"),
            std::string::npos)
      << r.out;
}

TEST(Sweep, InterruptedSweepResumesWhereItStopped) {
  const std::string dir = test::fresh_directory("sweep_interrupted") + "/sweep";
  std::vector<std::string> argv = {SLAMVP_BINARY,
                                   "sweep",
                                   test::scenario_file("track_hw_corr"),
                                   "--out",
                                   dir,
                                   "-q",
                                   "--jobs",
                                   "1",
                                   "--grid",
                                   "run.seed=1,2,3,4",
                                   "--set",
                                   "run.frames=12",
                                   "--set",
                                   "run.dump_depth=false",
                                   "--metric",
                                   "frames.count"};
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  // Interrupted once the first point is complete and the second is running.
  for (int i = 0; i < 600 && !fs::exists(dir + "/seed=2.partial"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(dir + "/seed=1/metrics.json"));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  // The running point ended as an interrupted run; the later ones never started.
  EXPECT_TRUE(fs::exists(dir + "/seed=2.failed/error.txt"));
  EXPECT_FALSE(fs::exists(dir + "/seed=3.log"));
  const std::string csv = test::read_file(dir + "/sweep.csv");
  EXPECT_NE(csv.find("\nseed=2,2,failed,interrupted by signal 2"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nseed=3,3,not run,,\n"), std::string::npos) << csv;
  struct stat first {};
  ASSERT_EQ(::stat((dir + "/seed=1/metrics.json").c_str(), &first), 0);

  argv.erase(std::find(argv.begin(), argv.end(), "-q"));
  const auto r = test::run_process(argv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: 4 points, 1 complete, 0 invalid, running 3"), std::string::npos)
      << r.err;
  struct stat again {};
  ASSERT_EQ(::stat((dir + "/seed=1/metrics.json").c_str(), &again), 0);
  EXPECT_EQ(first.st_ino, again.st_ino);
  EXPECT_FALSE(fs::exists(dir + "/seed=2.failed"));
  for (const char* seed : {"1", "2", "3", "4"}) {
    const json m = test::json_file(dir + "/seed=" + seed + "/metrics.json");
    EXPECT_EQ(m["frames"]["count"], 12) << seed;
  }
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
      {{"--grid", "run.frames=-1,-2"},
       "sweep: point frames=-1: --set run.frames=-1: run.frames: expected a non-negative "
       "integer, got '-1' (and every other point is refused too)\n"},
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

namespace {

// A private single-node Slurm cluster for one test: munged, slurmctld and
// slurmd from Debian's slurm-wlm and munge, with their key, config, state,
// sockets and logs in a temporary directory and ports the kernel picked.
// Nothing of the machine's own Slurm (if any) is used: SLURM_CONF points here.
class SlurmCluster {
 public:
  static std::string missing() {
    for (const char* p : {"munged", "slurmctld", "slurmd", "sbatch", "sinfo"})
      if (!installed(p))
        return std::string(p) +
               " is not installed (Debian's slurm-wlm and munge; scripts/setup.sh)";
    if (::geteuid() != 0) return "slurmd runs jobs as any user only as root";
    return {};
  }

  SlurmCluster() {
    char tmpl[] = "/tmp/slamvp-slurm-XXXXXX";  // short: munge's socket path has a limit
    dir_ = ::mkdtemp(tmpl);
    ::chmod(dir_.c_str(), 0755);
    fs::create_directories(dir_ + "/state");
    fs::create_directories(dir_ + "/spool");
    {
      std::ofstream key(dir_ + "/munge.key", std::ios::binary);
      std::ifstream random("/dev/urandom", std::ios::binary);
      std::vector<char> bytes(1024);
      random.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      key.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    ::chmod((dir_ + "/munge.key").c_str(), 0600);
    const auto munge = test::run_process(
        {"/usr/sbin/munged", "--force", "--socket=" + dir_ + "/munge.socket",
         "--key-file=" + dir_ + "/munge.key", "--log-file=" + dir_ + "/munged.log",
         "--pid-file=" + dir_ + "/munged.pid", "--seed-file=" + dir_ + "/munged.seed"});
    if (munge.exit_code != 0) {
      error_ = "munged did not start: " + munge.err;
      return;
    }
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    const std::string name = std::string(host).substr(0, std::string(host).find('.'));
    const int ctld_port = free_port(), slurmd_port = free_port();
    std::ofstream conf(dir_ + "/slurm.conf");
    conf << "ClusterName=slamvptest\n"
         << "SlurmctldHost=" << name << "(127.0.0.1)\n"
         << "SlurmUser=root\nSlurmdUser=root\n"
         << "AuthType=auth/munge\nCredType=cred/munge\n"
         << "AuthInfo=socket=" << dir_ << "/munge.socket\n"
         << "SlurmctldPort=" << ctld_port << "\nSlurmdPort=" << slurmd_port << "\n"
         << "StateSaveLocation=" << dir_ << "/state\nSlurmdSpoolDir=" << dir_ << "/spool\n"
         << "SlurmctldPidFile=" << dir_ << "/slurmctld.pid\n"
         << "SlurmdPidFile=" << dir_ << "/slurmd.pid\n"
         << "SlurmctldLogFile=" << dir_ << "/slurmctld.log\n"
         << "SlurmdLogFile=" << dir_ << "/slurmd.log\n"
         << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
         << "JobAcctGatherType=jobacct_gather/none\n"
         << "AccountingStorageType=accounting_storage/none\nJobCompType=jobcomp/none\n"
         << "SchedulerType=sched/backfill\nSelectType=select/cons_tres\n"
         << "SelectTypeParameters=CR_Core\nReturnToService=2\nMpiDefault=none\n"
         << "NodeName=" << name
         << " NodeAddr=127.0.0.1 CPUs=" << std::max(1u, std::thread::hardware_concurrency())
         << " State=UNKNOWN\n"
         << "PartitionName=test Nodes=" << name << " Default=YES MaxTime=INFINITE State=UP\n";
    conf.close();
    ::setenv("SLURM_CONF", (dir_ + "/slurm.conf").c_str(), 1);
    ctld_ = start({"/usr/sbin/slurmctld", "-D", "-i", "-f", dir_ + "/slurm.conf"},
                  dir_ + "/slurmctld.out");
    slurmd_ = start({"/usr/sbin/slurmd", "-D", "-f", dir_ + "/slurm.conf", "-N", name},
                    dir_ + "/slurmd.out");
    // Up when the node is idle (a few seconds).
    for (int i = 0; i < 120; ++i) {
      const auto r = test::run_process({"/usr/bin/sinfo", "-h", "-o", "%t"});
      if (r.exit_code == 0 && r.out.rfind("idle", 0) == 0) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    error_ = "the node did not come up in 30 s:\n" + test::read_file(dir_ + "/slurmctld.log") +
             test::read_file(dir_ + "/slurmd.log");
  }

  ~SlurmCluster() {
    for (pid_t pid : {slurmd_, ctld_})
      if (pid > 0) {
        ::kill(pid, SIGTERM);
        ::waitpid(pid, nullptr, 0);
      }
    const std::string munged_pid = test::read_file(dir_ + "/munged.pid");
    if (!munged_pid.empty()) ::kill(std::stoi(munged_pid), SIGTERM);
    ::unsetenv("SLURM_CONF");
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  const std::string& error() const { return error_; }

 private:
  static int free_port() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
    socklen_t len = sizeof addr;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
    ::close(fd);
    return ntohs(addr.sin_port);
  }

  static pid_t start(const std::vector<std::string>& argv, const std::string& log) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    return pid;
  }

  std::string dir_, error_;
  pid_t ctld_ = -1, slurmd_ = -1;
};

}  // namespace

TEST(Sweep, SlurmJobArrayOnAPrivateClusterGivesTheSameCsv) {
  if (const std::string why = SlurmCluster::missing(); !why.empty()) GTEST_SKIP() << why;
  SlurmCluster cluster;
  ASSERT_EQ(cluster.error(), "");
  const std::string dir = test::fresh_directory("sweep_slurm") + "/sweep";
  std::vector<std::string> argv = sweep_command(dir);
  argv.insert(argv.end(), {"--engine", "slurm"});
  const auto r = test::run_process(argv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_six_runs(dir);
  EXPECT_EQ(test::read_file(dir + "/sweep.csv"), expected_csv());
  // One array task per point, each with its own output file.
  size_t tasks = 0;
  for (const auto& e : fs::directory_iterator(dir))
    tasks += e.path().filename().string().rfind("slurm-", 0) == 0 && e.path().extension() == ".out";
  EXPECT_EQ(tasks, 6u);

  // --no-wait returns once submitted; --collect gathers what is done.
  const std::string later = test::fresh_directory("sweep_slurm_nowait") + "/sweep";
  std::vector<std::string> submit = sweep_command(later);
  submit.insert(submit.end(), {"--engine", "slurm", "--no-wait"});
  const auto s = test::run_process(submit);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("array tasks submitted; when they are done: slamvp sweep --collect"),
            std::string::npos)
      << s.out;
  for (int i = 0; i < 240; ++i) {
    const auto q = test::run_process({"/usr/bin/squeue", "-h"});
    if (q.exit_code == 0 && q.out.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  const auto c = test::run_process({SLAMVP_BINARY, "sweep", "--collect", later});
  ASSERT_EQ(c.exit_code, 0) << c.out << c.err;
  EXPECT_EQ(test::read_file(later + "/sweep.csv"), expected_csv());
}
