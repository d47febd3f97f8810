// The camera's frame period through the CLI: htotal x vtotal / pclk exactly,
// and frames.csv's start times on it, derived here from the scenario's own
// parameters (an odd pixel clock, so rounding to picoseconds shows).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "tests/support/process.h"
#include "tests/support/shared_data.h"
#include "vp/scenario/scenario.h"

TEST(CameraTiming, FramePeriodIsHtotalTimesVtotalOverThePixelClock) {
  const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/platform_traffic.yaml";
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

namespace {
test::ProcessResult run_default(const std::string& out, const std::vector<std::string>& sets) {
  std::vector<std::string> argv = {
      SLAMVP_BINARY, "run", std::string(SLAMVP_SOURCE_DIR) + "/scenarios/platform_traffic.yaml",
      "--out",       out,   "-q"};
  for (const auto& s : sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  return test::run_process(argv);
}
}  // namespace

TEST(CameraSources, TheSyntheticSourceWritesItsGroundTruthNextToTheRun) {
  const std::string dir = test::fresh_directory("camera-truth");
  const auto r = run_default(dir + "/run", {"traffic=[]", "run.frames=2", "run.trace.categories=[]",
                                            "run.dump_depth=true"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream poses(test::read_file(dir + "/run/groundtruth.tum"));
  std::string line;
  std::vector<double> stamps;
  while (std::getline(poses, line)) {
    if (line.empty() || line[0] == '#') continue;
    double v[8];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf %lf %lf", &v[0], &v[1], &v[2],
                          &v[3], &v[4], &v[5], &v[6], &v[7]),
              8)
        << line;
    EXPECT_NEAR(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7], 1.0, 1e-8);
    stamps.push_back(v[0]);
  }
  // A pose per frame begun (run.frames done, and the next one started), at its start time.
  ASSERT_GE(stamps.size(), 2u);
  EXPECT_DOUBLE_EQ(stamps[0], 0.0);
  EXPECT_NEAR(stamps[1], 800.0 * 525.0 / 25175000.0, 1e-9);
  const std::string k = test::read_file(dir + "/run/intrinsics.yaml");
  // fx = (width / 2) / tan(fov / 2), cx = (width - 1) / 2, from the scenario's defaults.
  const vp::Scenario sc = vp::config::load_scenario(
      std::string(SLAMVP_SOURCE_DIR) + "/scenarios/platform_traffic.yaml", {"traffic=[]"});
  char fx[64], cx[64];
  std::snprintf(fx, sizeof fx, "fx: %.9f\n",
                0.5 * static_cast<double>(sc.camera.width) /
                    std::tan(0.5 * sc.camera.source.fov_deg * M_PI / 180.0));
  std::snprintf(cx, sizeof cx, "cx: %.9f\n", 0.5 * static_cast<double>(sc.camera.width - 1));
  EXPECT_NE(k.find(fx), std::string::npos) << k << " lacks " << fx;
  EXPECT_NE(k.find(cx), std::string::npos) << k << " lacks " << cx;
  for (size_t n = 0; n < stamps.size(); ++n) {
    char name[48];
    std::snprintf(name, sizeof name, "/run/depth/%06zu.png", n);
    EXPECT_FALSE(test::read_file(dir + name).empty()) << name;
  }
}

TEST(CameraSources, AFolderSourceEndsTheRunWhenItRunsOut) {
  const std::string images = test::shared_images().string();
  SLAMVP_NEEDS_DIRECTORY(images);
  const std::string dir = test::fresh_directory("camera-folder");
  const auto r =
      run_default(dir + "/run", {"traffic=[]", "camera.source.kind=folder",
                                 "camera.source.path=" + images, "camera.source.size_policy=resize",
                                 "run.frames=0", "run.sim_time=10 s", "run.trace.categories=[]"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = nlohmann::json::parse(test::read_file(dir + "/run/metrics.json"));
  EXPECT_EQ(m["end_reason"], "source_end");
  size_t images_in_folder = 0;
  for (const auto& e : std::filesystem::directory_iterator(images)) {
    const std::string ext = e.path().extension().string();
    images_in_folder += ext == ".png" || ext == ".jpg";
  }
  EXPECT_EQ(m["frames"]["count"], images_in_folder);
  EXPECT_EQ(m["camera"]["frames"], images_in_folder);
}

TEST(CameraSources, AnUnreadableImageFailsTheRunNamingTheFrameAndTheFile) {
  const std::string dir = test::fresh_directory("camera-bad-image");
  std::filesystem::create_directories(dir + "/images");
  test::write_file(dir + "/images/000.png", "not a PNG");
  const auto r = run_default(dir + "/run", {"traffic=[]", "camera.source.kind=folder",
                                            "camera.source.path=" + dir + "/images"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("slamvp: error: slamvp/camera: frame 0: " + dir +
                       "/images/000.png: not a readable image\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/run"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/run.failed/metrics.json"));
}

TEST(CameraSources, AnImageMissingFromADataSetsListIsOneLineWithoutOpenCvsOwn) {
  // OpenCV's "[ WARN:0@0.03] ... findDecoder imread_(...): can't open/read
  // file" must not reach stderr beside our error (with -q or without).
  const std::string dir = test::fresh_directory("camera-missing-image");
  std::filesystem::create_directories(dir + "/tum");
  test::write_file(dir + "/tum/rgb.txt", "1.0 rgb/missing.png\n");
  const auto r = run_default(
      dir + "/run", {"traffic=[]", "camera.source.kind=tum", "camera.source.path=" + dir + "/tum"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("slamvp: error: slamvp/camera: frame 0: " + dir +
                       "/tum/rgb/missing.png: image file not found\n"),
            std::string::npos)
      << r.err;
  // (Compared by content, not whole: a sanitizer build adds its own lines.)
  EXPECT_EQ(r.err.find("[ WARN"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("findDecoder"), std::string::npos) << r.err;
}

TEST(CameraSources, AnEurocRunWritesTheStreamedIntrinsicsAndTheDataSetsStamps) {
  // A 752 x 480 EuRoC sequence on a 640 x 480 camera. Centre-cropped, the
  // frames are the images from x = 56: intrinsics.yaml's cx is the sensor's
  // minus 56, fx, fy and cy kept. Resized, fx scales by 640 / 752 and
  // cx' = (cx + 0.5) * 640 / 752 - 0.5. groundtruth.tum keeps every digit of
  // the nanosecond stamps (a double once turned ...762142976 into ...762143135).
  const std::string root = test::fresh_directory("camera-euroc") + "/MH_01";
  const std::string cam = root + "/mav0/cam0";
  std::filesystem::create_directories(cam + "/data");
  std::filesystem::create_directories(root + "/mav0/state_groundtruth_estimate0");
  cv::Mat image(480, 752, CV_8UC1);
  cv::randu(image, 0, 256);
  ASSERT_TRUE(cv::imwrite(cam + "/data/a.png", image));
  test::write_file(cam + "/data.csv",
                   "#timestamp [ns],filename\n1403636579762142976,a.png\n"
                   "1403636579812142976,a.png\n");
  test::write_file(cam + "/sensor.yaml",
                   "%YAML:1.0\nresolution: [752, 480]\n"
                   "intrinsics: [458.654, 457.296, 367.215, 248.375]\n");
  test::write_file(root + "/mav0/state_groundtruth_estimate0/data.csv",
                   "#timestamp,px,py,pz,qw,qx,qy,qz\n1403636579762142976,1,2,3,1,0,0,0\n"
                   "1403636579812142976,1,2,3,1,0,0,0\n");
  struct Case {
    const char* policy;
    double fx, fy, cx, cy;
  };
  const double s = 640.0 / 752.0;
  for (const Case c : {Case{"crop", 458.654, 457.296, 367.215 - 56, 248.375},
                       Case{"resize", 458.654 * s, 457.296, (367.215 + 0.5) * s - 0.5, 248.375}}) {
    SCOPED_TRACE(c.policy);
    const std::string dir = test::fresh_directory(std::string("camera-euroc-") + c.policy);
    const auto r = run_default(
        dir + "/run", {"traffic=[]", "camera.source.kind=euroc", "camera.source.path=" + root,
                       std::string("camera.source.size_policy=") + c.policy, "run.frames=0",
                       "run.trace.categories=[]"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    char expected[512];
    std::snprintf(expected, sizeof expected,
                  "width: 640\nheight: 480\nfx: %.9f\nfy: %.9f\ncx: %.9f\ncy: %.9f\n", c.fx, c.fy,
                  c.cx, c.cy);
    const std::string k = test::read_file(dir + "/run/intrinsics.yaml");
    EXPECT_NE(k.find(expected), std::string::npos) << k << "lacks\n" << expected;
    const std::string truth = test::read_file(dir + "/run/groundtruth.tum");
    EXPECT_NE(truth.find("\n1403636579.762142976 1.000000000 2.000000000 3.000000000 "),
              std::string::npos)
        << truth;
    EXPECT_NE(truth.find("\n1403636579.812142976 "), std::string::npos) << truth;
  }
}

TEST(CameraSources, DepthImagesAreWrittenOnlyWhenAskedFor) {
  // Depth PNGs cost disk (903 MB for 5,000 frames) and their zlib takes the
  // host core the renderer needs, so none are written unless asked for. The
  // scenario leaves run.dump_depth at its default.
  const std::string dir = test::fresh_directory("camera-no-depth");
  const auto r =
      run_default(dir + "/run", {"traffic=[]", "run.frames=2", "run.trace.categories=[]"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/depth"));
  EXPECT_FALSE(test::read_file(dir + "/run/groundtruth.tum").empty());
  EXPECT_FALSE(test::read_file(dir + "/run/intrinsics.yaml").empty());
}

TEST(CameraSources, ATruncatedPngIsOneLineWithoutLibpngsOwn) {
  // libpng's own "libpng error: Read Error" must not reach stderr beside our
  // line.
  const std::string dir = test::fresh_directory("camera-truncated-png");
  std::filesystem::create_directories(dir + "/images");
  cv::Mat image(48, 64, CV_8UC1);
  cv::randu(image, 0, 256);
  std::vector<uchar> png;
  ASSERT_TRUE(cv::imencode(".png", image, png));
  test::write_file(dir + "/images/a.png", std::string(png.begin(), png.begin() + png.size() / 2));
  const auto r = run_default(dir + "/run", {"traffic=[]", "camera.source.kind=folder",
                                            "camera.source.path=" + dir + "/images",
                                            "camera.width=64", "camera.height=48"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir + "/images/a.png: not a readable image\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("libpng"), std::string::npos) << r.err;
}
