// The CPU's debugger control (what the gdb stub drives): a breakpoint
// stops before its instruction runs, a step runs exactly one, a requested
// stop is taken in WFI, a watched store stops after it, and stopping changes
// neither what the firmware does, the instructions counted nor when
// anything happens.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "tests/support/process.h"
#include "vp/kernel/frame_table.h"
#include "vp/scenario/scenario.h"
#include "vp/top/platform.h"

using Stop = vp::CortexA9::DebugStop;

TEST(CpuDebug, ABreakpointAndAStepStopWhereAskedAndLeaveTheCountAlone) {
  // The reference: the same firmware run by the CLI, no debugger.
  const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_hello.yaml";
  const std::string dir = test::fresh_directory("cpu-debug-reference");
  ASSERT_EQ(
      test::run_process({SLAMVP_BINARY, "run", scenario, "--out", dir + "/run", "-q"}).exit_code,
      0);
  const auto reference = nlohmann::json::parse(test::read_file(dir + "/run/metrics.json"));

  const vp::Scenario s = vp::config::load_scenario(scenario);
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::FrameTable frames(tracer);
  vp::Platform platform("top", s, stats, tracer, frames);
  vp::CortexA9& cpu = *platform.cpu;
  const uint32_t main_address =
      vp::load_elf(vp::config::firmware_path(s), s.platform.ddr.base, s.platform.ddr.size.bytes)
          .symbols.at("main")
          .address;

  struct Seen {
    Stop why;
    uint32_t pc, pc_register;
    uint64_t instructions;
    uint32_t word;
  };
  std::vector<Seen> stops;
  cpu.add_breakpoint(main_address);
  cpu.on_debug_stop = [&](Stop why, uint32_t pc) {
    uint32_t word = 0;
    EXPECT_TRUE(cpu.read_memory(pc, &word, 4));
    stops.push_back({why, pc, cpu.read_register(15), cpu.instructions(), word});
    if (stops.size() == 1) {
      cpu.remove_breakpoint(main_address);
      cpu.request_step();
    }
  };
  sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_MS));

  ASSERT_EQ(stops.size(), 2u);
  EXPECT_EQ(stops[0].why, Stop::Breakpoint);
  EXPECT_EQ(stops[0].pc, main_address);
  EXPECT_EQ(stops[0].pc_register, main_address);
  EXPECT_EQ(stops[1].why, Stop::Step);
  EXPECT_EQ(stops[1].pc, main_address + 4);  // main starts with a MOVW, not a branch
  EXPECT_EQ(stops[1].instructions, stops[0].instructions + 1);
  EXPECT_EQ(stops[1].word, 0xE92D4010u);  // hello's second instruction: push {r4, lr}
  EXPECT_TRUE(cpu.halted());
  EXPECT_EQ(cpu.exit_code(), 0);
  EXPECT_EQ(cpu.instructions(), reference["cpu"]["instructions"].get<uint64_t>());
  EXPECT_EQ(platform.console_text(), "hello from the Cortex-A9\n");
}

namespace {

struct Reference {
  nlohmann::json metrics;
  std::string results;  // symbols/selftest_results.bin
};

// The self-test as the CLI runs it, no debugger: timer interrupts taken
// from WFI, nested priorities, float and NEON, a read of every peripheral.
Reference selftest_reference(const std::string& name) {
  const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_selftest.yaml";
  const std::string dir = test::fresh_directory(name);
  EXPECT_EQ(
      test::run_process({SLAMVP_BINARY, "run", scenario, "--out", dir + "/run", "-q"}).exit_code,
      0);
  return {nlohmann::json::parse(test::read_file(dir + "/run/metrics.json")),
          test::read_file(dir + "/run/symbols/selftest_results.bin")};
}

// What a debugged run must reproduce exactly: every instruction, the time
// of the end, the CPU's figures and what the firmware computed.
void expect_same_run(const Reference& ref, vp::Platform& platform, vp::StatsRegistry& stats,
                     const std::string& dump_dir) {
  vp::CortexA9& cpu = *platform.cpu;
  EXPECT_TRUE(cpu.halted());
  EXPECT_EQ(cpu.exit_code(), 0);
  EXPECT_EQ(cpu.instructions(), ref.metrics["cpu"]["instructions"].get<uint64_t>());
  EXPECT_EQ(sc_core::sc_time_stamp().to_seconds(), ref.metrics["sim_time_s"].get<double>());
  EXPECT_EQ(stats.to_json()["cpu"], ref.metrics["cpu"]);
  platform.dump_symbols(dump_dir);
  EXPECT_EQ(test::read_file(dump_dir + "/selftest_results.bin"), ref.results);
}

// The self-test's platform, built in this process.
struct SelftestPlatform {
  vp::Scenario s =
      vp::config::load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_selftest.yaml");
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::FrameTable frames{tracer};
  vp::Platform platform{"top", s, stats, tracer, frames};
};

}  // namespace

TEST(CpuDebug, SteppingEveryInstructionOfTheSelftestChangesNothing) {
  const Reference ref = selftest_reference("cpu-debug-step-reference");
  SelftestPlatform p;
  vp::CortexA9& cpu = *p.platform.cpu;
  uint64_t steps = 0, it_steps = 0, miscounted = 0, time_went_back = 0;
  uint64_t last_count = 0;
  uint32_t last_pc = 0;
  sc_core::sc_time last_time;
  cpu.stop_at_start();
  cpu.on_debug_stop = [&](Stop why, uint32_t pc) {
    if (why == Stop::Step) {
      ++steps;
      // One instruction a step; a Thumb IT instruction and the 1-4 it makes
      // conditional run as one (unicorn cannot stop inside the block).
      uint16_t halfword = 0;
      cpu.read_memory(last_pc & ~1u, &halfword, 2);
      const bool it = (last_pc & 1u) && (halfword & 0xFF00u) == 0xBF00u && (halfword & 0xFu);
      const uint64_t expected = it ? 5 - static_cast<uint64_t>(__builtin_ctz(halfword & 0xFu)) : 1;
      if (it) ++it_steps;
      if (cpu.instructions() != last_count + expected) ++miscounted;
    }
    if (cpu.debug_time() < last_time) ++time_went_back;
    last_count = cpu.instructions();
    last_time = cpu.debug_time();
    last_pc = pc;
    cpu.request_step();
  };
  sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_MS));
  EXPECT_GT(steps, 25000u);
  EXPECT_GT(it_steps, 0u);  // the self-test's Thumb code has IT blocks
  EXPECT_EQ(miscounted, 0u);
  EXPECT_EQ(time_went_back, 0u);
  expect_same_run(ref, p.platform, p.stats, test::fresh_directory("cpu-debug-step-dump"));
}

// A host thread's stop request (gdb's Ctrl-C) reaches a CPU asleep in WFI
// through the kernel's async update; the run then goes on as before.
TEST(CpuDebug, AStopRequestedFromAnotherThreadIsTakenInWfiAndChangesNothing) {
  const Reference ref = selftest_reference("cpu-debug-interrupt-reference");
  SelftestPlatform p;
  vp::CortexA9& cpu = *p.platform.cpu;
  std::vector<Stop> stops;
  sc_core::sc_time stopped_at;
  cpu.on_debug_stop = [&](Stop why, uint32_t) {
    stops.push_back(why);
    stopped_at = sc_core::sc_time_stamp();
  };
  // Run until the CPU sleeps in WFI, then ask from a host thread.
  const sc_core::sc_time slice(1, sc_core::SC_US);
  while (sc_core::sc_get_status() != sc_core::SC_STOPPED && !cpu.sleeping())
    sc_core::sc_start(slice);
  ASSERT_NE(sc_core::sc_get_status(), sc_core::SC_STOPPED);
  const sc_core::sc_time asked = sc_core::sc_time_stamp();
  std::thread([&cpu] { cpu.request_stop_from_host(); }).join();
  sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_MS));
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0], Stop::Interrupt);
  EXPECT_EQ(stopped_at, asked);  // at once: the kernel's next delta, no time later
  expect_same_run(ref, p.platform, p.stats, test::fresh_directory("cpu-debug-interrupt-dump"));
}

// A watched store stops the CPU after the instruction, with the value in memory.
TEST(CpuDebug, AWatchedStoreStopsAfterItsInstructionAndChangesNothing) {
  const Reference ref = selftest_reference("cpu-debug-watch-reference");
  SelftestPlatform p;
  vp::CortexA9& cpu = *p.platform.cpu;
  const vp::ElfSymbol results = vp::load_elf(vp::config::firmware_path(p.s), p.s.platform.ddr.base,
                                             p.s.platform.ddr.size.bytes)
                                    .symbols.at("selftest_results");
  uint64_t hits = 0, pending = 0, stops = 0, wrong = 0, outside = 0;
  cpu.watch_filter = [&](uint64_t address, unsigned size, bool write) {
    if (address + size <= results.address || address >= results.address + results.size)
      return false;
    if (!write) return false;  // stores only
    ++hits;
    ++pending;
    return true;
  };
  cpu.set_watching(true);
  cpu.on_debug_stop = [&](Stop why, uint32_t) {
    ++stops;
    if (why != Stop::Watch || pending == 0) ++wrong;  // a stop only after a matched store
    pending = 0;
    uint8_t byte = 0;  // the store has happened: memory is readable and stands still
    if (!cpu.read_memory(static_cast<uint32_t>(results.address), &byte, 1)) ++outside;
  };
  sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_MS));
  EXPECT_GT(stops, 4u);    // the firmware fills its results one field at a time
  EXPECT_GE(hits, stops);  // an STRD or STM matches more than once
  EXPECT_EQ(pending, 0u);  // every matched store was followed by a stop
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(outside, 0u);
  expect_same_run(ref, p.platform, p.stats, test::fresh_directory("cpu-debug-watch-dump"));
}
