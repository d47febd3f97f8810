// Features end to end (scenarios/features_*.yaml): the firmware gets each
// frame's list from the FAST + BRIEF IP (hw) or extracts it itself (sw); both
// give byte-identical features/ dumps, in the documented format, and
// frames.csv counts what the dumps hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "ip/fast_brief/config.h"
#include "tests/support/brief_reference.h"
#include "tests/support/csv.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"
#include "tests/support/texture_frames.h"
#include "vp/scenario/scenario.h"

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

TEST(Features, FirmwareDumpsEqualOpenCvFastAndAReferenceBriefOnCameraFrames) {
  // End to end: camera frames the test made (the sample images at the
  // camera's size: as they are, padded, or resized by the test), streamed
  // by the camera through the IP and the DMA into DDR, handed over by the
  // firmware; each frame's dump equals cv::FAST on that frame (positions,
  // scores, raster order, the first max_features) with the descriptors of
  // the test's own BRIEF — in both mappings.
  const fs::path images = test::shared_images();
  SLAMVP_NEEDS_DIRECTORY(images);
  const std::string dir = test::fresh_directory("features-vs-opencv");
  const vp::Scenario s =
      vp::config::load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/features_image.yaml");
  const cv::Size size(static_cast<int>(s.camera.width), static_cast<int>(s.camera.height));
  std::vector<cv::Mat> frames;
  for (const char* name : {"basketball1.png", "left01.jpg", "fruits.jpg", "building.jpg"}) {
    const cv::Mat grey = cv::imread((images / name).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(grey.empty()) << name;
    cv::Mat frame;
    if (grey.size() == size) {
      frame = grey;
    } else if (grey.cols <= size.width && grey.rows <= size.height) {
      cv::copyMakeBorder(grey, frame, 0, size.height - grey.rows, 0, size.width - grey.cols,
                         cv::BORDER_REFLECT_101);
    } else {
      cv::resize(grey, frame, size, 0, 0, cv::INTER_LINEAR);
    }
    frames.push_back(frame);
  }
  fs::create_directories(dir + "/frames");
  for (size_t n = 0; n < frames.size(); ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "%03u.png", static_cast<unsigned>(n));
    ASSERT_TRUE(cv::imwrite(dir + "/frames/" + name, frames[n]));
  }
  const auto& ip = s.device<vp::FastBriefConfig>("fast_brief");
  const int threshold = static_cast<int>(ip.threshold);
  const bool nms = ip.nms;
  const size_t max_features = ip.max_features;
  const std::vector<test::BriefPair> pattern = test::regenerate_brief_pattern();
  for (const char* mapping : {"hw", "sw"}) {
    SCOPED_TRACE(mapping);
    const std::string out = run("features_image.yaml", std::string("features-vs-opencv-") + mapping,
                                {"--set", "camera.source.path=" + dir + "/frames", "--set",
                                 std::string("software.mapping.extract=") + mapping});
    size_t compared = 0;
    for (size_t n = 0; n < frames.size(); ++n) {
      std::vector<cv::KeyPoint> kp;
      cv::FAST(frames[n], kp, threshold, nms, cv::FastFeatureDetector::TYPE_9_16);
      std::string expected = "x,y,score,descriptor\n";
      for (size_t i = 0; i < std::min(kp.size(), max_features); ++i) {
        const int x = static_cast<int>(kp[i].pt.x), y = static_cast<int>(kp[i].pt.y);
        expected += std::to_string(x) + "," + std::to_string(y) + "," +
                    std::to_string(static_cast<int>(kp[i].response)) + "," +
                    test::reference_brief_hex(frames[n], x, y, pattern) + "\n";
      }
      char name[48];
      std::snprintf(name, sizeof name, "/features/frame_%06u.csv", static_cast<unsigned>(n));
      ASSERT_EQ(test::read_file(out + name), expected) << "frame " << n;
      EXPECT_EQ(test::csv_cell(test::read_file(out + "/frames.csv"), n, "features"),
                std::to_string(std::min(kp.size(), max_features)));
      compared += std::min(kp.size(), max_features);
    }
    EXPECT_GT(compared, 1000u);
  }
}

TEST(Features, HwAndSwAgreeAtTheDataSetsOwnSizes) {
  // The firmware reads the camera's size from the platform: at EuRoC's
  // 752 x 480, KITTI's 1241 x 376, 720p, VGA and a frame shorter than VGA
  // (584 x 388), with only camera.width/height given (the timing derived),
  // both mappings give byte-identical dumps, on the synthetic camera and on
  // a folder of frames written at that size, with features over the whole
  // width (the rightmost within 32 px of the right edge).
  struct Size {
    unsigned width, height;
  };
  for (const Size size :
       {Size{752, 480}, Size{1241, 376}, Size{584, 388}, Size{1280, 720}, Size{640, 480}}) {
    const std::string name = std::to_string(size.width) + "x" + std::to_string(size.height);
    SCOPED_TRACE(name);
    const std::string frames = test::fresh_directory("features-size-frames-" + name) + "/frames";
    test::write_scrolling_texture(frames, static_cast<int>(size.width),
                                  static_cast<int>(size.height), 3);
    const std::vector<std::string> common = {"--set", "camera.width=" + std::to_string(size.width),
                                             "--set",
                                             "camera.height=" + std::to_string(size.height)};
    const std::vector<std::pair<std::string, std::vector<std::string>>> sources = {
        {"synthetic", {"--set", "run.frames=3", "--set", "camera.fps=10"}},
        // The dense texture gives the IP's 1000 features a frame: the CPU
        // needs longer than 30 fps gives it.
        {"folder",
         {"--set", "camera.source.kind=folder", "--set", "camera.source.path=" + frames, "--set",
          "run.frames=0", "--set", "camera.fps=2", "--set", "run.sim_time=3 s"}}};
    for (const auto& [source, source_sets] : sources) {
      SCOPED_TRACE(source);
      std::vector<std::string> sets = common;
      sets.insert(sets.end(), source_sets.begin(), source_sets.end());
      const std::string hw = run("features_hw.yaml", "features-size-hw-" + source + name, sets);
      const std::string sw = run("features_sw.yaml", "features-size-sw-" + source + name, sets);
      expect_same_dumps(hw, sw, 3);
      unsigned rightmost = 0;
      for (const auto& [file, text] : dumps(hw)) {
        std::istringstream lines(text);
        std::string line;
        std::getline(lines, line);
        while (std::getline(lines, line))
          rightmost = std::max(rightmost, unsigned(std::stoul(line)));
      }
      EXPECT_LT(rightmost, size.width - 3);  // FAST's candidates end 3 pixels from the border
      if (source == "folder") {
        EXPECT_GE(rightmost + 32, size.width);
      }
    }
  }
}
