// Features end to end (scenarios/features_*.yaml): the firmware gets each
// frame's list from the FAST + BRIEF IP (hw) or extracts it itself (sw); both
// give byte-identical features/ dumps, in the documented format, and
// frames.csv counts what the dumps hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace fs = std::filesystem;

namespace {

std::string run(const std::string& scenario, const std::string& name,
                std::vector<std::string> extra = {}) {
  const std::string dir = test::fresh_directory(name);
  std::vector<std::string> argv{
      SLAMVP_BINARY, "run",        std::string(SLAMVP_SOURCE_DIR) + "/scenarios/" + scenario,
      "--out",       dir + "/run", "-q"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const auto r = test::run_process(argv);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir + "/run";
}

// "x,y,score,descriptor": three decimal numbers, then 32 lowercase hex digits.
// (Checked by hand: GCC 12's <regex> trips -Werror=maybe-uninitialized.)
bool is_feature_row(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream row(line);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
  if (cells.size() != 4 || cells[3].size() != 32) return false;
  for (size_t i = 0; i < 3; ++i)
    if (cells[i].empty() || cells[i].find_first_not_of("0123456789") != std::string::npos)
      return false;
  return cells[3].find_first_not_of("0123456789abcdef") == std::string::npos;
}

std::map<std::string, std::string> dumps(const std::string& run_dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(run_dir + "/features"))
    files[e.path().filename().string()] = test::read_file(e.path().string());
  return files;
}

// frames.csv's features column, per frame.
std::map<std::string, std::string> feature_counts(const std::string& run_dir) {
  std::istringstream csv(test::read_file(run_dir + "/frames.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto column = std::find(header.begin(), header.end(), "features") - header.begin();
  std::map<std::string, std::string> counts;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (static_cast<size_t>(column) < cells.size() && !cells[static_cast<size_t>(column)].empty())
      counts[cells[0]] = cells[static_cast<size_t>(column)];
  }
  return counts;
}

void expect_same_dumps(const std::string& hw, const std::string& sw, size_t frames) {
  const auto a = dumps(hw), b = dumps(sw);
  ASSERT_EQ(a.size(), frames);
  ASSERT_EQ(b.size(), frames);
  const auto counts = feature_counts(hw);
  size_t features = 0;
  for (const auto& [name, text] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_EQ(text, b.at(name)) << name << " differs between hw and sw";
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line, "x,y,score,descriptor");
    size_t rows = 0;
    for (; std::getline(lines, line); ++rows)
      ASSERT_TRUE(is_feature_row(line)) << name << ": " << line;
    const std::string frame = std::to_string(std::stoul(name.substr(6, 6)));
    EXPECT_EQ(counts.at(frame), std::to_string(rows)) << name;
    features += rows;
  }
  EXPECT_GT(features, frames);  // not a run of empty lists
}

}  // namespace

TEST(Features, HwAndSwMappingsGiveByteIdenticalDumps) {
  const std::string hw = run("features_hw.yaml", "features-hw");
  const std::string sw = run("features_sw.yaml", "features-sw");
  expect_same_dumps(hw, sw, 10);
  EXPECT_NE(test::read_file(hw + "/console.log").find("extraction on the IP"), std::string::npos);
  EXPECT_NE(test::read_file(sw + "/console.log").find("extraction on the CPU"), std::string::npos);
}

TEST(Features, HwAndSwAgreeOnTheSampleImages) {
  const fs::path images = test::shared_images();
  SLAMVP_NEEDS_DIRECTORY(images);
  const std::string hw = run("features_image.yaml", "features-image-hw");
  const std::string sw =
      run("features_image.yaml", "features-image-sw", {"--set", "software.mapping.extract=sw"});
  size_t count = 0;
  for (const auto& e : fs::directory_iterator(images))
    count += e.path().extension() == ".png" || e.path().extension() == ".jpg";
  expect_same_dumps(hw, sw, count);
}

TEST(Features, SameScenarioAndSeedGiveIdenticalOutputs) {
  const std::string a = run("features_hw.yaml", "features-repeat-a");
  const std::string b = run("features_hw.yaml", "features-repeat-b");
  for (const char* f : {"frames.csv", "trace.json", "console.log"})
    EXPECT_EQ(test::read_file(a + "/" + f), test::read_file(b + "/" + f)) << f;
  EXPECT_EQ(dumps(a), dumps(b));
  // The IP's trace track: a slice per frame, first pixel to list in memory.
  const std::string trace = test::read_file(a + "/trace.json");
  EXPECT_NE(trace.find("\"fast_brief\""), std::string::npos);
  EXPECT_NE(trace.find("\"cat\":\"ip\""), std::string::npos);
}

TEST(Features, AFrameTheIpMissedEndsTheRunWithTheFirmwaresMessage) {
  // The camera starts at 0 s, before the firmware has enabled the IP: its
  // first list is of frame 1, and the firmware says so and exits with 1.
  const std::string dir = test::fresh_directory("features-missed");
  const auto r = test::run_process({SLAMVP_BINARY, "run",
                                    std::string(SLAMVP_SOURCE_DIR) + "/scenarios/features_hw.yaml",
                                    "--out", dir + "/run", "-q", "--set", "camera.start=0s"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the firmware exited with code 1"), std::string::npos) << r.err;
  EXPECT_NE(test::read_file(dir + "/run.failed/console.log")
                .find("list 0 is of camera frame 1: a frame was missed"),
            std::string::npos);
}

TEST(Features, ACpuTooSlowForTheFrameRateIsReported) {
  // Real images at 30 fps: the CPU's extraction of a busy image takes longer
  // than two frame periods, and the VDMA overwrites the frame it works on.
  const fs::path images = test::shared_images();
  SLAMVP_NEEDS_DIRECTORY(images);
  const std::string dir = test::fresh_directory("features-too-slow");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", std::string(SLAMVP_SOURCE_DIR) + "/scenarios/features_image.yaml",
       "--out", dir + "/run", "-q", "--set", "software.mapping.extract=sw", "--set",
       "camera.fps=30"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(test::read_file(dir + "/run.failed/console.log")
                .find("was overwritten before its extraction ended"),
            std::string::npos);
}
