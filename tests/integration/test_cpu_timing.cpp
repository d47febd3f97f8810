// Interrupt timing measured by the firmware itself, against the bound the
// parameters give: the ISS runs up to one quantum ahead of SystemC time, so
// an interrupt is seen at most one quantum late.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"
#include "vp/scenario/scenario.h"

TEST(CpuTiming, TimerInterruptLatencyAndPeriodAreWithinOneQuantum) {
  const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_timer_irq.yaml";
  const std::string dir = test::fresh_directory("cpu-timer-irq");
  const auto r =
      test::run_process({SLAMVP_BINARY, "run", scenario, "--out", dir + "/run", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string console = test::read_file(dir + "/run/console.log");
  unsigned irqs = 0, period = 0;
  unsigned long latency = 0, min_period = 0, max_period = 0;
  ASSERT_EQ(
      std::sscanf(console.c_str(),
                  "timer_irq: irqs=%u period_ticks=%u max_latency_ticks=%lu min_period_ticks=%lu "
                  "max_period_ticks=%lu",
                  &irqs, &period, &latency, &min_period, &max_period),
      5)
      << console;
  const vp::Scenario s = vp::config::load_scenario(scenario);
  // One quantum in timer ticks: instructions x CPI / f_cpu, at PERIPHCLK = f_cpu / 2.
  const double quantum_s = static_cast<double>(s.platform.cpu.quantum_instructions) *
                           s.platform.cpu.cpi / static_cast<double>(s.platform.cpu.clock.hz);
  const double quantum_ticks = quantum_s * static_cast<double>(s.platform.cpu.clock.hz / 2);
  EXPECT_EQ(irqs, 10u);
  EXPECT_LE(static_cast<double>(latency), quantum_ticks);
  EXPECT_GE(static_cast<double>(min_period), period - quantum_ticks);
  EXPECT_LE(static_cast<double>(max_period), period + quantum_ticks);
  const nlohmann::json m = nlohmann::json::parse(test::read_file(dir + "/run/metrics.json"));
  EXPECT_EQ(m["cpu"]["exit_code"], 0);
  EXPECT_GT(m["cpu"]["idle_fraction"].get<double>(), 0.5);  // it waited in WFI, not spinning
}
