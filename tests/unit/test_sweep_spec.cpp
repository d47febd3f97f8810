// The sweep section (vp/config/sweep.h): expansion order, point names,
// command-line axes, and the problems a malformed section gives.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vp/config/loader.h"
#include "vp/config/sweep.h"
#include "vp/scenario/scenario.h"

using vp::config::expand;
using vp::config::parse_axis;
using vp::config::SweepSpec;

namespace {

std::string write_scenario(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "slamvp-sweep-spec-tests";
  std::filesystem::create_directories(dir);
  const auto path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

std::vector<std::string> names(const std::vector<vp::config::SweepPoint>& points) {
  std::vector<std::string> out;
  for (const auto& p : points) out.push_back(p.name);
  return out;
}

std::vector<std::string> problems_of(const std::string& file) {
  try {
    vp::config::load_scenario(file);
  } catch (const vp::config::ScenarioError& e) {
    return e.lines();
  }
  return {};
}

}  // namespace

TEST(SweepSpec, GridIsTheProductWithTheLastKeyFastestThenTheZip) {
  SweepSpec spec;
  spec.grid = {{"a.x", {"1", "2"}}, {"b.y", {"p", "q", "r"}}};
  spec.zip = {{"c.z", {"10", "20"}}, {"d.w", {"u", "v"}}};
  const auto points = expand(spec);
  ASSERT_EQ(points.size(), 12u);
  EXPECT_EQ(points[0].name, "x=1,y=p,z=10,w=u");
  EXPECT_EQ(points[1].name, "x=1,y=p,z=20,w=v");
  EXPECT_EQ(points[2].name, "x=1,y=q,z=10,w=u");
  EXPECT_EQ(points[11].name, "x=2,y=r,z=20,w=v");
  EXPECT_EQ(points[11].overrides(),
            (std::vector<std::string>{"a.x=2", "b.y=r", "c.z=20", "d.w=v"}));
}

TEST(SweepSpec, NamesKeepAsMuchOfAKeyAsMakesItUnique) {
  SweepSpec spec;
  spec.grid = {{"traffic.0.bandwidth_MBps", {"100"}},
               {"traffic.1.bandwidth_MBps", {"200"}},
               {"camera.pclk_hz", {"25.175 MHz"}},
               {"run.trace.categories", {"[all]"}}};
  EXPECT_EQ(names(expand(spec)),
            (std::vector<std::string>{
                "0.bandwidth_MBps=100,1.bandwidth_MBps=200,pclk_hz=25.175_MHz,categories=_all_"}));
}

TEST(SweepSpec, ValuesThatReadAlikeOnceSafeAreNumbered) {
  SweepSpec spec;
  spec.grid = {{"software.firmware", {"a/b", "a_b"}}};
  EXPECT_EQ(names(expand(spec)), (std::vector<std::string>{"firmware=a_b", "firmware=a_b~1"}));
}

TEST(SweepSpec, RefusesRepeatsAndUnevenZips) {
  SweepSpec twice;
  twice.grid = {{"run.seed", {"1"}}};
  twice.zip = {{"run.seed", {"2"}}};
  EXPECT_THROW(expand(twice), std::invalid_argument);
  SweepSpec repeated;
  repeated.grid = {{"run.seed", {"1", "2", "1"}}};
  EXPECT_THROW(expand(repeated), std::invalid_argument);
  SweepSpec uneven;
  uneven.zip = {{"run.seed", {"1", "2"}}, {"run.frames", {"1"}}};
  EXPECT_THROW(expand(uneven), std::invalid_argument);
}

TEST(SweepSpec, CommandLineAxesSplitAtCommasOutsideBracketsAndQuotes) {
  const auto a = parse_axis("--grid", "run.trace.categories=[bus, mem],[],'a,b'");
  EXPECT_EQ(a.key, "run.trace.categories");
  EXPECT_EQ(a.values, (std::vector<std::string>{"[bus, mem]", "[]", "'a,b'"}));
  EXPECT_THROW(parse_axis("--grid", "run.seed"), std::invalid_argument);
  EXPECT_THROW(parse_axis("--grid", "run.seed="), std::invalid_argument);
  EXPECT_THROW(parse_axis("--grid", "run.seed=1,,2"), std::invalid_argument);
}

TEST(SweepSpec, SectionIsReadWithFlowValuesAndMetrics) {
  const std::string file = write_scenario("sweep_ok", R"(run:
  frames: 1
sweep:
  grid:
    run.seed: [1, 2]
    run.trace.categories: [[bus, mem], []]
  metrics: [frames.fps]
)");
  EXPECT_TRUE(problems_of(file).empty());
  const SweepSpec spec = vp::config::load_sweep(file);
  ASSERT_EQ(spec.grid.size(), 2u);
  EXPECT_EQ(spec.grid[1].values, (std::vector<std::string>{"[bus, mem]", "[]"}));
  EXPECT_EQ(spec.metrics, (std::vector<std::string>{"frames.fps"}));
  EXPECT_EQ(expand(spec).size(), 4u);
}

TEST(SweepSpec, MalformedSectionsNameFileLineAndKey) {
  const std::string file = write_scenario("sweep_bad", R"(sweep:
  gird:
    run.seed: [1]
  grid:
    run.frames: 3
  zip:
    run.seed: [1, 2]
    run.sim_time: [1 ms]
  metrics: {a: b}
)");
  const auto problems = problems_of(file);
  ASSERT_EQ(problems.size(), 4u) << ::testing::PrintToString(problems);
  EXPECT_EQ(problems[0],
            file + ":2:3: sweep.gird: unknown key 'gird' (known here: grid, zip, metrics)");
  EXPECT_EQ(problems[1],
            file + ":5:17: sweep.grid.run.frames: expected a non-empty list of values");
  EXPECT_EQ(problems[2], file +
                             ":9:12: sweep.metrics: expected a list of metrics.json paths "
                             "(frames.fps, ...)");
  EXPECT_EQ(problems[3], file +
                             ":7:5: sweep.zip: 'run.sim_time' has 1 values, 'run.seed' 2: zip "
                             "lists go together and must be as long");
}
