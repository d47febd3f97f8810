// The CPU's debugger control (what a gdb stub will drive): a breakpoint
// stops before its instruction runs, a step runs exactly one, and stopping
// changes neither what the firmware does nor the instructions counted.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
