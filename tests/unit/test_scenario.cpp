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
      load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/platform_traffic.yaml", {"run.seed=9"}));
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

// Video timings (vp/camera/README.md, "Video timing"). Expected values are the
// standards' published figures, or derived by hand from the CVT-RB rule.
TEST(CameraTiming, PresetsGiveTheStandardsTotalsAndClocks) {
  const Scenario hd = load_scenario(write_scenario("t720p", "camera:\n  timing: 720p\n"));
  EXPECT_EQ(hd.camera.timing, "720p");
  EXPECT_EQ(hd.camera.width, 1280u);
  EXPECT_EQ(hd.camera.height, 720u);
  EXPECT_EQ(hd.camera.h_total, 1650u);  // CEA-861 VIC 4
  EXPECT_EQ(hd.camera.v_total, 750u);
  EXPECT_EQ(hd.camera.pclk_hz.hz, 74'250'000u);
  const Scenario full = load_scenario(write_scenario("t1080p", "camera:\n  timing: 1080p\n"));
  EXPECT_EQ(full.camera.h_total, 2200u);  // CEA-861 VIC 16
  EXPECT_EQ(full.camera.v_total, 1125u);
  EXPECT_EQ(full.camera.pclk_hz.hz, 148'500'000u);
  // A preset's clock may be changed (720p30 at half the clock); its sizes not.
  const Scenario half =
      load_scenario(write_scenario("t720p30", "camera:\n  timing: 720p\n  pclk_hz: 37.125 MHz\n"));
  EXPECT_EQ(half.camera.pclk_hz.hz, 37'125'000u);
  EXPECT_EQ(half.camera.h_total, 1650u);
}

TEST(CameraTiming, AutoPicksThePresetOfTheSameSize) {
  const Scenario vga = load_scenario(write_scenario("tvga", ""));
  EXPECT_EQ(vga.camera.timing, "vga");
  EXPECT_EQ(vga.camera.h_total, 800u);
  EXPECT_EQ(vga.camera.v_total, 525u);
  const Scenario hd =
      load_scenario(write_scenario("tauto720", "camera:\n  width: 1280\n"), {"camera.height=720"});
  EXPECT_EQ(hd.camera.timing, "720p");
  EXPECT_EQ(hd.camera.h_total, 1650u);
  EXPECT_EQ(hd.camera.pclk_hz.hz, 74'250'000u);
}

TEST(CameraTiming, OnlyTheSizeGivenDerivesCvtReducedBlanking) {
  // 1241x376 at 60 Hz: h_total = 1241 + 160; h_period_est = (16666.67 - 460) /
  // 376 = 43.10 us, so 460 us of blanking is floor(10.67) + 1 = 11 lines, less
  // than 3 + 10 (aspect other than the listed) + 6 = 19: v_total = 395; clock
  // 60 x 1401 x 395 = 33.2037 MHz, down to the 0.25 MHz step: 33 MHz.
  const Scenario kitti =
      load_scenario(write_scenario("tkitti", ""), {"camera.width=1241", "camera.height=376"});
  EXPECT_EQ(kitti.camera.timing, "cvt_rb");
  EXPECT_EQ(kitti.camera.h_total, 1401u);
  EXPECT_EQ(kitti.camera.v_total, 395u);
  EXPECT_EQ(kitti.camera.pclk_hz.hz, 33'000'000u);
  // At a set 10 fps the clock is derived for 10 Hz and rounded up, so the rate
  // is reachable: h_period_est = 264.7 us, 2 lines < 19, v_total = 395;
  // 10 x 1401 x 395 = 5.53395 MHz, up to 5.75 MHz.
  const Scenario slow = load_scenario(write_scenario("tkitti10", "camera:\n  fps: 10\n"),
                                      {"camera.width=1241", "camera.height=376"});
  EXPECT_EQ(slow.camera.v_total, 395u);
  EXPECT_EQ(slow.camera.pclk_hz.hz, 5'750'000u);
  // Asked for by name at 720p and 1080p: the published CVT-RB modes
  // (1440 x 741 at 64.00 MHz, 2080 x 1111 at 138.50 MHz).
  const Scenario rb720 = load_scenario(
      write_scenario("trb720", "camera:\n  timing: cvt_rb\n  width: 1280\n  height: 720\n"));
  EXPECT_EQ(rb720.camera.h_total, 1440u);
  EXPECT_EQ(rb720.camera.v_total, 741u);
  EXPECT_EQ(rb720.camera.pclk_hz.hz, 64'000'000u);
  const Scenario rb1080 = load_scenario(
      write_scenario("trb1080", "camera:\n  timing: cvt_rb\n  width: 1920\n  height: 1080\n"));
  EXPECT_EQ(rb1080.camera.h_total, 2080u);
  EXPECT_EQ(rb1080.camera.v_total, 1111u);
  EXPECT_EQ(rb1080.camera.pclk_hz.hz, 138'500'000u);
  // A given total is kept; the clock follows it.
  const Scenario given =
      load_scenario(write_scenario("tgiven", ""),
                    {"camera.width=1241", "camera.height=376", "camera.h_total=1500"});
  EXPECT_EQ(given.camera.h_total, 1500u);
  EXPECT_EQ(given.camera.v_total, 395u);
  EXPECT_EQ(given.camera.pclk_hz.hz, 35'500'000u);  // 60 x 1500 x 395 = 35.55 MHz, down
}

TEST(CameraTiming, TheResolvedScenarioSaysWhichRuleAndLoadsBack) {
  const std::string file = write_scenario("tresolved", "");
  const Scenario s = load_scenario(file, {"camera.width=752", "camera.height=480"});
  const std::string text = vp::config::resolved_yaml(s);
  EXPECT_NE(text.find("timing: \"cvt_rb\""), std::string::npos);
  const Scenario again = load_scenario(write_scenario("tresolved_again", text));
  EXPECT_EQ(again.camera.timing, "cvt_rb");
  EXPECT_EQ(again.camera.h_total, s.camera.h_total);
  EXPECT_EQ(again.camera.v_total, s.camera.v_total);
  EXPECT_EQ(again.camera.pclk_hz.hz, s.camera.pclk_hz.hz);
}

TEST(CameraTiming, ProblemsNameTheKeyAtFault) {
  // A preset fixes the size: the key that differs is named where it was set.
  const std::string file = write_scenario("tclash", "camera:\n  timing: 720p\n  width: 1241\n");
  const auto lines = problems_of(file);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], file +
                          ":3:10: camera.width: 1241 is not the 1280 of camera.timing 720p "
                          "(CEA-861 VIC 4, 1280x720p60); leave it out, or choose camera.timing "
                          "cvt_rb or custom");
  // custom keeps the keys' defaults: VGA's h_total, left at its default, is at
  // fault, and the problem is not blamed on the last --set.
  const std::string plain = write_scenario("tcustom", "camera:\n  timing: custom\n");
  const auto custom = problems_of(plain, {"camera.width=1241", "camera.height=376"});
  ASSERT_EQ(custom.size(), 1u);
  EXPECT_EQ(custom[0], plain + ": camera.h_total: 800 is less than camera.width 1241");
  // A total given too small is named at its --set.
  const auto small = problems_of(write_scenario("tsmall", ""),
                                 {"camera.width=1241", "camera.height=376", "camera.h_total=1000"});
  ASSERT_EQ(small.size(), 1u);
  EXPECT_EQ(small[0],
            "--set camera.h_total=1000: camera.h_total: 1000 is less than camera.width 1241");
}
