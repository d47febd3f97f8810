// The camera -> VDMA -> DDR path of scenarios/camera_vga.yaml, with the
// firmware driving the VDMA: every frame the VDMA reports written is, byte
// for byte, the image the source produced for it (read back from DDR through
// the TLM debug interface), in the buffer the ring order gives.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sw/apps/camera_frames/results.h"
#include "tests/support/process.h"
#include "vp/periph/memory_map.h"
#include "vp/periph/vdma/vdma.h"
#include "vp/scenario/scenario.h"
#include "vp/top/platform.h"

TEST(Vdma, EveryFrameInDdrIsTheSourceImage) {
  const std::string file = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/camera_vga.yaml";
  const vp::Scenario s = vp::config::load_scenario(file);
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::FrameTable frames(tracer);
  vp::Platform platform("top", s, stats, tracer, frames);
  // An independent copy of the source: the same scenario and seed give the same images.
  auto reference = vp::make_image_source(s.camera, SLAMVP_SOURCE_DIR "/scenarios", s.run.seed);
  const int w = static_cast<int>(s.camera.width), h = static_cast<int>(s.camera.height);
  std::vector<uint64_t> checked, buffers;
  frames.on_done = [&](uint64_t frame, const sc_core::sc_time&) {
    const auto buffer = platform.component<vp::Vdma>("vdma")->buffer_of(frame);
    ASSERT_TRUE(buffer) << "frame " << frame;
    cv::Mat in_ddr(h, w, CV_8UC1);
    platform.debug_read(*buffer, in_ddr.data, static_cast<unsigned>(w * h));
    const cv::Mat expected =
        reference->frame(frame, platform.camera.pixel_time(frame, 0, 0).to_seconds()).grey;
    EXPECT_EQ(cv::norm(in_ddr, expected, cv::NORM_INF), 0.0) << "frame " << frame;
    checked.push_back(frame);
    buffers.push_back(*buffer);
  };
  sc_core::sc_start(vp::to_sc_time(s.run.sim_time));
  ASSERT_TRUE(platform.cpu->halted());
  EXPECT_EQ(platform.cpu->exit_code(), 0) << platform.console_text();
  // Frame 0 began before the firmware started the VDMA: it waits for frame 1's start.
  EXPECT_EQ(checked, (std::vector<uint64_t>{1, 2, 3, 4, 5, 6}));
  // Circular mode through three buffers the firmware took in turn from the
  // platform's buffer memory (sim control's PLATFORM registers: above the
  // firmware's region), each a frame rounded up to 4 KiB.
  const uint64_t base = uint64_t{SLAMVP_FIRMWARE_BASE} + SLAMVP_FIRMWARE_SIZE;
  const uint64_t frame_bytes = (s.camera.width * s.camera.height + 4095) / 4096 * 4096;
  for (size_t i = 0; i < buffers.size(); ++i)
    EXPECT_EQ(buffers[i], base + (i % 3) * frame_bytes) << "frame " << checked[i];
}

TEST(Vdma, TheFirmwareCountsFramesByInterruptAtTheCameraPeriod) {
  const std::string dir = test::fresh_directory("vdma-firmware");
  const std::string file = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/camera_vga.yaml";
  const auto r = test::run_process({SLAMVP_BINARY, "run", file, "--out", dir + "/run", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  camera_frames_results res;
  const std::string bytes = test::read_file(dir + "/run/symbols/camera_frames_results.bin");
  ASSERT_EQ(bytes.size(), sizeof res);
  std::memcpy(&res, bytes.data(), sizeof res);
  EXPECT_EQ(res.frames, CAMERA_FRAMES_COUNT);
  EXPECT_EQ(res.version, 0x63000000u);
  EXPECT_EQ(res.status & 0xFFF0u & ~0x7000u, 0u);  // no error bits
  // Interrupt to interrupt: the frame period, h_total x v_total pixel clocks, in timer
  // ticks (333.33 MHz), give or take the interrupt latency bound (a quantum: 5000 ticks).
  const vp::Scenario s = vp::config::load_scenario(file);
  const double period_ticks = static_cast<double>(s.camera.h_total * s.camera.v_total) /
                              static_cast<double>(s.camera.pclk_hz.hz) *
                              static_cast<double>(s.platform.cpu.clock.hz / 2);
  const double quantum_ticks = static_cast<double>(s.platform.cpu.quantum_instructions) / 2.0;
  for (unsigned i = 1; i < res.frames; ++i) {
    EXPECT_NEAR(static_cast<double>(res.done_ticks[i] - res.done_ticks[i - 1]), period_ticks,
                quantum_ticks)
        << "frame " << i;
    EXPECT_EQ(res.buffer[i], i % 3);
  }
  const auto m = nlohmann::json::parse(test::read_file(dir + "/run/metrics.json"));
  EXPECT_EQ(m["vdma"]["frames"], CAMERA_FRAMES_COUNT);
  EXPECT_EQ(m["vdma"]["dropped_lines"], 0);
  EXPECT_EQ(m["bus"]["masters"]["vdma"]["bytes"],
            CAMERA_FRAMES_COUNT * s.camera.width * s.camera.height);
  // Line mode and pixel mode: the same frames at the same times.
  const auto p = test::run_process(
      {SLAMVP_BINARY, "run", file, "--out", dir + "/pixel", "-q", "--set", "camera.mode=pixel"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(test::read_file(dir + "/pixel/frames.csv"), test::read_file(dir + "/run/frames.csv"));
}

namespace {
// Mean of t_vdma_ns - t_end_ns over the frames the VDMA wrote: how long after
// its readout a frame is all in DDR.
double mean_write_behind_ns(const std::string& csv_text) {
  std::istringstream csv(csv_text);
  std::string line;
  std::getline(csv, line);
  double sum = 0;
  int n = 0;
  while (std::getline(csv, line)) {
    unsigned long long frame;
    double start, end, vdma;
    if (std::sscanf(line.c_str(), "%llu,%lf,%lf,%lf", &frame, &start, &end, &vdma) == 4) {
      sum += vdma - end;
      ++n;
    }
  }
  return n ? sum / n : 0;
}
}  // namespace

TEST(Vdma, UnderASaturatedDdrItsWritesWaitAndFramesLandLater) {
  const std::string dir = test::fresh_directory("vdma-contention");
  const std::string scenarios = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/";
  auto quiet = test::run_process(
      {SLAMVP_BINARY, "run", scenarios + "camera_vga.yaml", "--out", dir + "/quiet", "-q"});
  auto loaded = test::run_process(
      {SLAMVP_BINARY, "run", scenarios + "camera_contention.yaml", "--out", dir + "/loaded", "-q"});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  ASSERT_EQ(loaded.exit_code, 0) << loaded.err;  // the firmware still saw its six frames
  const auto q = nlohmann::json::parse(test::read_file(dir + "/quiet/metrics.json"));
  const auto l = nlohmann::json::parse(test::read_file(dir + "/loaded/metrics.json"));
  EXPECT_GT(l["ddr"]["utilization"].get<double>(), 0.5);
  const auto& qv = q["bus"]["masters"]["vdma"];
  const auto& lv = l["bus"]["masters"]["vdma"];
  EXPECT_GT(lv["latency_ns"]["mean"].get<double>(), 2 * qv["latency_ns"]["mean"].get<double>());
  EXPECT_GT(lv["wait_ns"].get<double>(), 10 * qv["wait_ns"].get<double>());
  EXPECT_EQ(l["vdma"]["frames"], q["vdma"]["frames"]);
  EXPECT_EQ(l["vdma"]["dropped_lines"], 0);  // the line buffer absorbed the waits
  EXPECT_GT(mean_write_behind_ns(test::read_file(dir + "/loaded/frames.csv")),
            2 * mean_write_behind_ns(test::read_file(dir + "/quiet/frames.csv")));
  // The trace has the VDMA's frames and its writes.
  const auto trace = nlohmann::json::parse(test::read_file(dir + "/loaded/trace.json"));
  size_t vdma_frames = 0;
  for (const auto& e : trace["traceEvents"])
    vdma_frames +=
        e["ph"] == "X" && e["cat"] == "mem" && e["name"].get<std::string>().rfind("frame ", 0) == 0;
  EXPECT_EQ(vdma_frames, 6u);
}

TEST(Vdma, AFirmwareBuiltForAnotherSizeGetsTheErrorBitsAndARunThatNamesBothSizes) {
  // sw/apps/vga_capture programs 640 x 480 from its own constants. On a
  // 752 x 480 camera each line is too long (EOL late); on 584 x 388 too
  // short (EOL early). With stop_on_geometry_error the run ends naming the
  // VDMA, the frame and both sizes; without, the firmware reads the bits.
  struct Case {
    const char* size;
    const char* sets[2];
    const char* message;
    const char* bits;
  };
  const Case cases[] = {
      {"752x480",
       {"camera.width=752", "camera.height=480"},
       "top.vdma: frame 1: line 0 has 752 pixels, HSIZE is 640 bytes (EOL late) (VDMASR "
       "0x0000c000): the firmware programmed a frame size the camera does not send",
       "VDMASR=0x0001c000 ErrIrq EOLLate"},
      {"584x388",
       {"camera.width=584", "camera.height=388"},
       "top.vdma: frame 1: line 0 has 584 pixels, HSIZE is 640 bytes (EOL early) (VDMASR "
       "0x00004100)",
       "VDMASR=0x00014100 ErrIrq EOLEarly"},
  };
  const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/camera_vga.yaml";
  for (const Case& c : cases) {
    SCOPED_TRACE(c.size);
    const std::string dir = test::fresh_directory(std::string("vdma-wrong-size-") + c.size);
    std::vector<std::string> argv{SLAMVP_BINARY, "run",
                                  scenario,      "--out",
                                  dir + "/run",  "-q",
                                  "--set",       "software.firmware=vga_capture",
                                  "--set",       "software.dump_symbols=[]",
                                  "--set",       c.sets[0],
                                  "--set",       c.sets[1]};
    const auto stopped = test::run_process(argv);
    EXPECT_EQ(stopped.exit_code, 1);
    EXPECT_NE(stopped.err.find(c.message), std::string::npos) << stopped.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/run"));

    const std::string dir2 = dir + "/bits";
    argv[4] = dir2;
    argv.push_back("--set");
    argv.push_back("platform.vdma.stop_on_geometry_error=false");
    const auto bits = test::run_process(argv);
    EXPECT_EQ(bits.exit_code, 1);  // the firmware's own verdict
    EXPECT_NE(test::read_file(dir2 + ".failed/console.log").find(c.bits), std::string::npos);
  }
  // At the size it was built for it runs clean.
  const std::string dir = test::fresh_directory("vdma-right-size");
  const auto r =
      test::run_process({SLAMVP_BINARY, "run", scenario, "--out", dir + "/run", "-q", "--set",
                         "software.firmware=vga_capture", "--set", "software.dump_symbols=[]"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::read_file(dir + "/run/console.log").find("VDMASR=0x00011000\n"),
            std::string::npos);
}

TEST(Vdma, FrameBuffersThatDoNotFitEndTheFirmwareNamingWhatAndHowMuch) {
  // 1080p frames in a 36 MiB DDR: the buffers start after the firmware's
  // region and end with the DDR, three 1920 x 1080 buffers at 4 KiB
  // alignment do not fit, and the firmware says so instead of writing
  // outside its memory.
  const uint64_t base = SLAMVP_FIRMWARE_BASE + SLAMVP_FIRMWARE_SIZE, end = 36ull << 20;
  const uint64_t frame = 1920 * 1080, align = 4096;
  const uint64_t second = (base + frame + align - 1) / align * align;
  const uint64_t left = end - (second + frame);
  ASSERT_LT(left, frame);
  const std::string dir = test::fresh_directory("vdma-out-of-memory");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", std::string(SLAMVP_SOURCE_DIR) + "/scenarios/camera_vga.yaml", "--out",
       dir + "/run", "-q", "--set", "camera.timing=1080p", "--set", "platform.ddr.size=36 MiB"});
  EXPECT_EQ(r.exit_code, 1);
  char expected[160];
  std::snprintf(
      expected, sizeof expected,
      "out of buffer memory: a frame buffer needs %llu bytes, %llu are left of [0x%08llx, "
      "0x%08llx)",
      static_cast<unsigned long long>(frame), static_cast<unsigned long long>(left),
      static_cast<unsigned long long>(base), static_cast<unsigned long long>(end));
  EXPECT_NE(test::read_file(dir + "/run.failed/console.log").find(expected), std::string::npos)
      << expected;
}
