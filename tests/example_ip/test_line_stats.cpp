// The example IP end to end, registered from its own folder only
// (SLAMVP_REGISTER_COMPONENT in model.cpp): a scenario enables it, the
// platform builds it, maps it and attaches its master, and every record it
// writes into DDR is its line's statistics in the source's image; its
// resources join the FPGA figures, its line the run summary, its rules the
// validator. The generic register-table test (tests/unit) runs in this
// binary too, over every registered component, this one included.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/example_ip/model.h"
#include "tests/support/process.h"
#include "vp/config/loader.h"
#include "vp/top/platform.h"
#include "vp/top/run_summary.h"

namespace {

// A 64 x 48 synthetic camera, 16 blanking pixels and 10 lines, 25 MHz.
// `camera`, `ip`: more keys of those sections; `run`: the run section's.
std::string scenario_file(const std::string& name, const std::string& camera = "",
                          const std::string& ip = "",
                          const std::string& run = "  frames: 3\n  sim_time: 1 s\n") {
  const std::string path = test::fresh_directory(name) + "/scenario.yaml";
  std::ofstream(path) << "camera:\n  width: 64\n  height: 48\n  h_total: 80\n  v_total: 58\n"
                         "  pclk_hz: 25 MHz\n"
                      << camera << "ips:\n  line_stats:\n    enabled: true\n"
                      << ip << "run:\n"
                      << run;
  return path;
}

}  // namespace

TEST(LineStats, EveryRecordInDdrIsItsLinesStatisticsInTheSourceImage) {
  const vp::Scenario s = vp::config::load_scenario(scenario_file("line-stats"));
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::FrameTable frames(tracer);
  vp::Platform platform("top", s, stats, tracer, frames);
  auto reference = vp::make_image_source(s.camera, ".", s.run.seed);
  const vp::LineStatsConfig& c = s.device<vp::LineStatsConfig>("line_stats");
  std::vector<uint64_t> checked;
  frames.on_done = [&](uint64_t frame, const sc_core::sc_time&) {
    const cv::Mat image =
        reference->frame(frame, platform.camera.pixel_time(frame, 0, 0).to_seconds()).grey;
    std::vector<line_stats_record> ring(48);
    platform.debug_read(c.base + (frame % c.ring) * 48 * 16,
                        reinterpret_cast<uint8_t*>(ring.data()), 48 * 16);
    for (int y = 0; y < 48; ++y) {
      double lo = 0, hi = 0;
      cv::minMaxLoc(image.row(y), &lo, &hi);
      const line_stats_record& r = ring[static_cast<size_t>(y)];
      EXPECT_EQ(r.frame, frame);
      EXPECT_EQ(r.line, y);
      EXPECT_EQ(r.min, lo) << "frame " << frame << " line " << y;
      EXPECT_EQ(r.max, hi) << "frame " << frame << " line " << y;
      EXPECT_EQ(r.sum, cv::sum(image.row(y))[0]) << "frame " << frame << " line " << y;
      EXPECT_EQ(r.pixels, 64u);
    }
    checked.push_back(frame);
    if (frame + 1 == s.run.frames) sc_core::sc_stop();  // as a run ends at run.frames
  };
  sc_core::sc_start(vp::to_sc_time(s.run.sim_time));
  EXPECT_EQ(checked, (std::vector<uint64_t>{0, 1, 2}));
  const nlohmann::json m = stats.to_json();
  EXPECT_EQ(m["line_stats"]["records"], 3 * 48) << m["line_stats"].dump();
  EXPECT_EQ(m["bus"]["masters"]["line_stats"]["bytes"], 3 * 48 * 16);
  // Its estimate (config.cpp): 2 x (4 + 4) + 2 x 32 + 150 + 400 LUTs.
  EXPECT_EQ(m["ips"]["line_stats"]["resources"]["lut"], 16 + 64 + 150 + 400);
  EXPECT_EQ(m["fpga"]["lut"]["used"], 16 + 64 + 150 + 400);
  const std::string summary = vp::format_run_summary(m);
  EXPECT_NE(summary.find("line_stats     144 line records, 3 frames"), std::string::npos)
      << summary;
}

TEST(LineStats, ItsOwnRulesAndTheCamerasAreCheckedAtLoad) {
  // The ring (2 x 48 x 16 = 1,536 bytes) must end inside the 512 MiB of DDR:
  // from 0x1FFFFA00 it ends at the last byte, from 0x1FFFFA10 past it.
  EXPECT_NO_THROW(
      vp::config::load_scenario(scenario_file("line-stats-edge", "", "    base: 0x1FFFFA00\n")));
  struct Bad {
    std::string camera, ip, run, what;
  };
  for (const Bad& bad :
       {Bad{"", "    base: 0x1FFFFA10\n", "  frames: 3\n",
            "ips.line_stats.base: the ring (1536 bytes"},
        Bad{"", "    base: 0x10000008\n", "  frames: 3\n", "ips.line_stats.base: the ring"},
        Bad{"  enabled: false\n", "", "  frames: 0\n  sim_time: 1 s\n",
            "camera.enabled: false, but line_stats is enabled and takes the camera's stream"}}) {
    try {
      vp::config::load_scenario(scenario_file("line-stats-bad", bad.camera, bad.ip, bad.run));
      ADD_FAILURE() << "accepted: " << bad.camera << bad.ip;
    } catch (const vp::config::ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.what), std::string::npos) << e.what();
    }
  }
}
