// The scenario layer in-process: defaults, overrides, the resolved form, and
// the exact wording and location of problems.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vp/scenario/scenario.h"

using vp::Scenario;
using vp::config::load_scenario;
using vp::config::ScenarioError;

namespace {

std::string write_scenario(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "slamvp-config-tests";
  std::filesystem::create_directories(dir);
  const auto path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

std::vector<std::string> problems_of(const std::string& file,
                                     const std::vector<std::string>& sets = {}) {
  try {
    load_scenario(file, sets);
  } catch (const ScenarioError& e) {
    return e.lines();
  }
  return {};
}

}  // namespace

TEST(Scenario, EmptyFileGivesTheDefaults) {
  const Scenario s = load_scenario(write_scenario("empty", ""));
  const Scenario d;
  EXPECT_EQ(s.name, "empty");
  EXPECT_EQ(s.run.frames, d.run.frames);
  EXPECT_EQ(s.camera.pclk_hz.hz, 25'175'000ull);
  EXPECT_EQ(s.platform.ddr.size.bytes, 512ull << 20);
  EXPECT_EQ(s.run.trace.categories, std::vector<std::string>{"all"});
  EXPECT_TRUE(s.traffic.empty());
}

TEST(Scenario, ValuesAndUnitsAreRead) {
  const Scenario s = load_scenario(write_scenario("values", R"(
camera:
  pclk_hz: 48 MHz
  fps: 30
run:
  sim_time: 2.5 ms
  trace: {categories: [bus, mem]}
traffic:
  - {name: a, base: 0x00200000, size: 8 KiB, burst_bytes: 64, bandwidth_MBps: 100}
)"));
  EXPECT_EQ(s.camera.pclk_hz.hz, 48'000'000ull);
  EXPECT_EQ(s.camera.fps, 30.0);
  EXPECT_EQ(s.run.sim_time.ps, 2'500'000'000ull);
  EXPECT_EQ(s.run.trace.categories, (std::vector<std::string>{"bus", "mem"}));
  ASSERT_EQ(s.traffic.size(), 1u);
  EXPECT_EQ(s.traffic[0].base, 0x200000ull);
  EXPECT_EQ(s.traffic[0].size.bytes, 8192ull);
}

TEST(Scenario, OverridesReplaceCreateAndAppend) {
  const std::string file =
      write_scenario("overrides", "run:\n  frames: 2\ntraffic:\n  - {name: a}\n");
  const Scenario s = load_scenario(
      file, {"run.frames=7", "camera.fps=25", "traffic.0.burst_bytes=256", "traffic.1.name=b",
             "traffic.1.port=hp1", "run.trace.categories=[camera]"});
  EXPECT_EQ(s.run.frames, 7u);
  EXPECT_EQ(s.camera.fps, 25.0);
  ASSERT_EQ(s.traffic.size(), 2u);
  EXPECT_EQ(s.traffic[0].burst_bytes.bytes, 256u);
  EXPECT_EQ(s.traffic[1].name, "b");
  EXPECT_EQ(s.run.trace.categories, std::vector<std::string>{"camera"});
  // A later override wins over an earlier one.
  EXPECT_EQ(load_scenario(file, {"run.frames=3", "run.frames=4"}).run.frames, 4u);
}

TEST(Scenario, ResolvedYamlLoadsBackToTheSameScenario) {
  const std::string file = vp::config::resolved_yaml(
      load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/default.yaml", {"run.seed=9"}));
  const std::string again = write_scenario("resolved", file);
  const std::string twice = vp::config::resolved_yaml(load_scenario(again));
  // Identical apart from the scenario name in the header comment.
  EXPECT_EQ(file.substr(file.find('\n')), twice.substr(twice.find('\n')));
  EXPECT_NE(file.find("seed: 9"), std::string::npos);
}

TEST(Scenario, EveryProblemIsReportedInFileOrder) {
  const std::string file =
      write_scenario("many", "run:\n  frames: x\n  seeds: 3\ncamera:\n  width: 1\n");
  const auto lines = problems_of(file);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], file + ":2:11: run.frames: expected a non-negative integer, got 'x'");
  EXPECT_EQ(lines[1], file + ":3:3: run.seeds: unknown key 'seeds' (did you mean 'seed'?)");
  EXPECT_EQ(lines[2], file + ":5:10: camera.width: 1 is below the minimum 16");
}

TEST(Scenario, OverrideProblemsNameTheOverride) {
  const std::string file = write_scenario("ovbad", "");
  const auto lines = problems_of(file, {"run.frams=3"});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "--set run.frams=3: run.frams: unknown key 'frams' (did you mean 'frames'?)");
}

TEST(Scenario, CrossKeyProblemsPointAtTheKeyToChange) {
  const std::string file = write_scenario("cross", "camera:\n  fps: 61\n");
  const auto lines = problems_of(file);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind(file + ":2:8: camera.fps: 61 fps leaves", 0), 0u) << lines[0];
}

TEST(Scenario, KeyReferenceListsEveryKey) {
  const std::string ref = vp::config::key_reference();
  for (const char* key : {"platform.ddr.clock", "camera.pclk_hz", "traffic.N.bandwidth_MBps",
                          "run.frames", "run.sim_time", "run.seed", "run.trace.categories"}) {
    EXPECT_NE(ref.find(key), std::string::npos) << key;
  }
}
