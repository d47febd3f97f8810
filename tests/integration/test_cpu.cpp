// Firmware on the Cortex-A9 ISS, run as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"
#include "vp/scenario/scenario.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
const std::string kScenarios = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/";
}

TEST(Cpu, HelloPrintsOnTheUartAndItsExitEndsTheRun) {
  const std::string dir = test::fresh_directory("cpu-hello");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", kScenarios + "cpu_hello.yaml", "--out", dir + "/run"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_file(dir + "/run/console.log"), "hello from the Cortex-A9\n");
  const json m = json::parse(test::read_file(dir + "/run/metrics.json"));
  EXPECT_EQ(m["end_reason"], "firmware_exit");
  EXPECT_EQ(m["cpu"]["exit_code"], 0);
  EXPECT_GT(m["cpu"]["instructions"].get<uint64_t>(), 1000u);
  // The firmware's trace marker is a named slice on the CPU's "firmware" track.
  const json trace = json::parse(test::read_file(dir + "/run/trace.json"));
  int cpu_pid = -1, firmware_tid = -1;
  for (const json& e : trace["traceEvents"]) {
    if (e["ph"] == "M" && e["name"] == "process_name" && e["args"]["name"] == "cpu")
      cpu_pid = e["pid"];
  }
  for (const json& e : trace["traceEvents"]) {
    if (e["ph"] == "M" && e["name"] == "thread_name" && e["pid"] == cpu_pid &&
        e["args"]["name"] == "firmware") {
      firmware_tid = e["tid"];
    }
  }
  int slices = 0;
  for (const json& e : trace["traceEvents"]) {
    if (e["ph"] == "X" && e["cat"] == "fw") {
      EXPECT_EQ(e["name"], "hello");
      EXPECT_EQ(e["pid"], cpu_pid);
      EXPECT_EQ(e["tid"], firmware_tid);
      EXPECT_GT(e["dur"].get<double>(), 0.0);
      ++slices;
    }
  }
  EXPECT_EQ(slices, 1);
  EXPECT_EQ(m["cpu"]["markers"], 1);
  // Simulated time is the instructions' cycles at the scenario's CPU clock.
  const vp::Scenario s = vp::config::load_scenario(kScenarios + "cpu_hello.yaml");
  EXPECT_NEAR(m["sim_time_s"].get<double>(),
              m["cpu"]["cycles"].get<double>() / static_cast<double>(s.platform.cpu.clock.hz),
              1e-9);
}

TEST(Cpu, TheExitWriteStopsTheIssAtOnceWhateverTheQuantum) {
  // compute's instruction count depends on nothing timed: the same for any
  // quantum, as long as the ISS stops at the exit write rather than running
  // on to the quantum's end (the firmware spins after it).
  uint64_t counts[3] = {};
  const char* quanta[3] = {"100", "10000", "1000000"};
  for (int i = 0; i < 3; ++i) {
    const std::string dir = test::fresh_directory(std::string("cpu-exit-") + quanta[i]);
    const auto r = test::run_process({SLAMVP_BINARY, "run", kScenarios + "cpu_compute.yaml",
                                      "--set", "software.compute.rounds=2000", "--set",
                                      std::string("platform.cpu.quantum_instructions=") + quanta[i],
                                      "--out", dir + "/run", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json m = json::parse(test::read_file(dir + "/run/metrics.json"));
    ASSERT_EQ(m["end_reason"], "firmware_exit");
    counts[i] = m["cpu"]["instructions"].get<uint64_t>();
  }
  EXPECT_GT(counts[0], 2000u * 5);
  EXPECT_EQ(counts[1], counts[0]);
  EXPECT_EQ(counts[2], counts[0]);
}

TEST(Cpu, AnUnmappedReadFailsTheRunNamingPcAddressAndInstruction) {
  const std::string dir = test::fresh_directory("cpu-fault");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", kScenarios + "cpu_fault.yaml", "--out", dir + "/run"});
  EXPECT_EQ(r.exit_code, 1);
  // One line: the fault, the PC of the load, the address, the instruction word (an ARM LDR).
  // (Under AddressSanitizer a warning about the coroutine stack may come first.)
  const size_t at = r.err.find("slamvp: error: ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const std::string line = r.err.substr(at, r.err.find('\n', at) - at);
  EXPECT_NE(line.find("read from unmapped memory at PC 0x001"), std::string::npos) << line;
  EXPECT_NE(line.find("address 0x30000000"), std::string::npos) << line;
  EXPECT_NE(line.find("instruction 0xe59"), std::string::npos) << line;
  EXPECT_FALSE(fs::exists(dir + "/run"));
  EXPECT_EQ(json::parse(test::read_file(dir + "/run.failed/metrics.json"))["status"], "failed");
  EXPECT_EQ(test::read_file(dir + "/run.failed/console.log"), "reading 30000000\n");
}

TEST(Cpu, AReportThePlatformCannotReadFailsTheRunSayingWhy) {
  const std::string dir = test::fresh_directory("cpu-bad-report");
  test::write_file(dir + "/bad_report.yaml",
                   "software:\n  firmware: bad_report\nrun:\n  frames: 0\n  sim_time: 1 ms\n");
  const auto r =
      test::run_process({SLAMVP_BINARY, "run", dir + "/bad_report.yaml", "--out", dir + "/run"});
  EXPECT_EQ(r.exit_code, 1);
  const size_t at = r.err.find("slamvp: error: ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const std::string line = r.err.substr(at, r.err.find('\n', at) - at);
  EXPECT_NE(line.find("bus error"), std::string::npos) << line;
  EXPECT_NE(line.find("feature report for frame 0: the list at 0x30000000 (24 bytes) is not "
                      "inside the DDR"),
            std::string::npos)
      << line;
  EXPECT_NE(line.find("address 0xe00f001c"), std::string::npos) << line;
}

TEST(Cpu, ConsoleFlagEchoesTheUartOnStdout) {
  const std::string dir = test::fresh_directory("cpu-console");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", kScenarios + "cpu_hello.yaml", "--out", dir + "/run", "--console"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The UART's line, then the directory and the summary.
  EXPECT_EQ(r.out.rfind("hello from the Cortex-A9\nrun directory: " + dir + "/run\nrun ", 0), 0u)
      << r.out;
}
