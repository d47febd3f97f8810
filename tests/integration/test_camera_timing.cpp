// The camera's frame period through the CLI: htotal x vtotal / pclk exactly,
// and frames.csv's start times on it, derived here from the scenario's own
// parameters (an odd pixel clock, so rounding to picoseconds shows).
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/process.h"
#include "vp/config/loader.h"

TEST(CameraTiming, FramePeriodIsHtotalTimesVtotalOverThePixelClock) {
  const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/default.yaml";
  const std::vector<std::string> sets = {"traffic=[]",         "camera.pclk_hz=24.999999 MHz",
                                         "camera.h_total=811", "camera.v_total=517",
                                         "run.frames=4",       "run.trace.categories=[]"};
  const std::string dir = test::fresh_directory("camera-period");
  std::vector<std::string> argv = {SLAMVP_BINARY, "run", scenario, "--out", dir + "/run", "-q"};
  for (const auto& s : sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  const auto r = test::run_process(argv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const vp::Scenario s = vp::config::load_scenario(scenario, sets);
  const long double pclk = static_cast<long double>(s.camera.pclk_hz.hz);
  const uint64_t frame_clocks = s.camera.h_total * s.camera.v_total;

  const auto m = nlohmann::json::parse(test::read_file(dir + "/run/metrics.json"));
  EXPECT_DOUBLE_EQ(m["camera"]["frame_period_ns"].get<double>(),
                   static_cast<double>(frame_clocks) * 1e9 / static_cast<double>(pclk));
  std::istringstream csv(test::read_file(dir + "/run/frames.csv"));
  std::string line;
  std::getline(csv, line);  // header
  uint64_t n = 0;
  while (std::getline(csv, line)) {
    unsigned long long frame = 0;
    double start_ns = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%llu,%lf", &frame, &start_ns), 2) << line;
    EXPECT_EQ(frame, n);
    // Edge n x frame_clocks at round(edge x 10^12 / pclk) ps, written in ns with 3 decimals.
    const long double ps = std::roundl(static_cast<long double>(n * frame_clocks) * 1e12L / pclk);
    char expected[64];
    std::snprintf(expected, sizeof expected, "%llu,%.3Lf,", static_cast<unsigned long long>(n),
                  ps / 1000.0L);
    EXPECT_EQ(line.rfind(expected, 0), 0u) << line << " vs " << expected;
    ++n;
  }
  EXPECT_GE(n, 4u);
}
