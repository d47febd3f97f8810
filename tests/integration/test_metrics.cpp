// The figures the README documents in metrics.json, each cross-checked on a
// run of features_hw (camera -> VDMA on hp0, FAST + BRIEF -> DMA on hp2, the
// firmware): against the scenario's parameters, against frames.csv and the
// features dumps, and against each other (a master's bytes are its port's
// and its DDR port's bytes). The figures' exact timing is derived in the
// component tests (test_vdma, test_ddr3_controller, test_fast_brief_model,
// test_correlator_model).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "ip/fast_brief/config.h"
#include "ip/fast_brief/regs.h"
#include "tests/support/csv.h"
#include "tests/support/process.h"
#include "vp/camera/video_timing.h"
#include "vp/kernel/clock.h"
#include "vp/periph/axi_dma/dma_config.h"
#include "vp/periph/vdma/vdma_config.h"
#include "vp/scenario/scenario.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct FeaturesRun {
  vp::Scenario s;
  json m;
  std::string frames_csv;
  std::string dir;
};

const FeaturesRun& features_run() {
  static const FeaturesRun run = [] {
    FeaturesRun r;
    const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/features_hw.yaml";
    r.s = vp::config::load_scenario(scenario);
    // One run per test process, in a directory of the test's own (ctest runs them in parallel).
    r.dir = test::fresh_directory(std::string("metrics-") +
                                  testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "/run";
    const auto p = test::run_process({SLAMVP_BINARY, "run", scenario, "--out", r.dir, "-q"});
    EXPECT_EQ(p.exit_code, 0) << p.err;
    r.m = json::parse(test::read_file(r.dir + "/metrics.json"));
    r.frames_csv = test::read_file(r.dir + "/frames.csv");
    return r;
  }();
  return run;
}

double number(const std::string& cell) {
  return std::stod(cell);
}

}  // namespace

TEST(Metrics, CameraFramesLinesAndRateFollowTheVideoTiming) {
  const FeaturesRun& r = features_run();
  const vp::VideoTiming timing = vp::VideoTiming::from(r.s.camera);
  const json& c = r.m["camera"];
  EXPECT_EQ(c["frames"], r.s.run.frames);
  EXPECT_EQ(c["lines"], r.s.run.frames * r.s.camera.height);
  EXPECT_DOUBLE_EQ(c["frame_rate_fps"].get<double>(), timing.frame_rate());
  EXPECT_NEAR(c["frame_period_ns"].get<double>(), 1e9 / timing.frame_rate(), 1e-6);
}

TEST(Metrics, FastBriefCountsAgreeWithFramesCsvTheDumpsAndTheDma) {
  const FeaturesRun& r = features_run();
  const json& f = r.m["fast_brief"];
  const uint64_t frames = r.s.run.frames;
  uint64_t features = 0, most = 0, fewest = UINT64_MAX;
  double slowest_ms = 0, fastest_ms = 1e300;
  for (uint64_t n = 0; n < frames; ++n) {
    const uint64_t k = std::stoull(test::csv_cell(r.frames_csv, n, "features"));
    features += k;
    most = std::max(most, k);
    fewest = std::min(fewest, k);
    // features_in_memory_ms: frame start to its last feature in memory.
    const double ms = (number(test::csv_cell(r.frames_csv, n, "t_features_ns")) -
                       number(test::csv_cell(r.frames_csv, n, "t_start_ns"))) /
                      1e6;
    slowest_ms = std::max(slowest_ms, ms);
    fastest_ms = std::min(fastest_ms, ms);
    // The dump holds the same count.
    char name[48];
    std::snprintf(name, sizeof name, "/features/frame_%06u.csv", static_cast<unsigned>(n));
    const std::string dump = test::read_file(r.dir + name);
    EXPECT_EQ(static_cast<uint64_t>(std::count(dump.begin(), dump.end(), '\n')), k + 1) << name;
  }
  EXPECT_EQ(f["frames"], frames);
  EXPECT_EQ(f["features"], features);
  EXPECT_EQ(f["dropped"], 0);
  EXPECT_EQ(f["lost"], 0);
  EXPECT_EQ(f["skipped_frames"], 0);
  EXPECT_EQ(f["features_per_frame"]["count"], frames);
  EXPECT_DOUBLE_EQ(f["features_per_frame"]["mean"].get<double>(),
                   static_cast<double>(features) / static_cast<double>(frames));
  EXPECT_EQ(f["features_per_frame"]["max"].get<double>(), static_cast<double>(most));
  EXPECT_EQ(f["features_per_frame"]["min"].get<double>(), static_cast<double>(fewest));
  EXPECT_NEAR(f["features_in_memory_ms"]["max"].get<double>(), slowest_ms, 1e-9);
  EXPECT_NEAR(f["features_in_memory_ms"]["min"].get<double>(), fastest_ms, 1e-9);
  // Every feature and one end record per frame crossed the stream into DDR
  // through the DMA's S2MM channel, one transfer per frame.
  const uint64_t stream = (features + frames) * FAST_BRIEF_RECORD_BYTES;
  EXPECT_EQ(f["stream_bytes"], stream);
  EXPECT_EQ(r.m["dma"]["s2mm"]["bytes"], stream);
  EXPECT_EQ(r.m["dma"]["s2mm"]["transfers"], frames);
  EXPECT_EQ(r.m["dma"]["mm2s"]["bytes"], 0);
  EXPECT_EQ(r.m["bus"]["masters"]["dma"]["bytes"], stream);
  // The FIFO held at least a record, never more than its size.
  const auto& ip = r.s.device<vp::FastBriefConfig>("fast_brief");
  EXPECT_GE(f["max_fifo_bytes"].get<uint64_t>(), FAST_BRIEF_RECORD_BYTES);
  EXPECT_LE(f["max_fifo_bytes"].get<uint64_t>(), ip.fifo.bytes);
}

TEST(Metrics, VdmaFramesAndBytesAreTheCamerasFrames) {
  const FeaturesRun& r = features_run();
  const json& v = r.m["vdma"];
  const uint64_t frames = r.s.run.frames, frame_bytes = r.s.camera.width * r.s.camera.height;
  EXPECT_EQ(v["frames"], frames);
  EXPECT_EQ(v["dropped_lines"], 0);
  EXPECT_EQ(r.m["bus"]["masters"]["vdma"]["bytes"], frames * frame_bytes);
  const auto& vdma = r.s.device<vp::VdmaConfig>("vdma");
  const uint64_t burst = vdma.max_burst_beats * 8;  // HP port: 64 bits
  EXPECT_EQ(r.m["bus"]["masters"]["vdma"]["transactions"],
            frames * r.s.camera.height * ((r.s.camera.width + burst - 1) / burst));
  EXPECT_GE(v["max_line_buffer_bytes"].get<uint64_t>(), burst);
  EXPECT_LE(v["max_line_buffer_bytes"].get<uint64_t>(), vdma.line_buffer.bytes);
  // Refreshes (one every tREFI) and the DMA's writes make some bursts wait
  // for the bus (the stall's exact value is derived in test_vdma).
  EXPECT_GT(v["stall_ns"].get<double>(), 0.0);
}

TEST(Metrics, EveryByteIsCountedOnceAtTheMasterThePortAndTheDdr) {
  const FeaturesRun& r = features_run();
  const json& masters = r.m["bus"]["masters"];
  const json& ports = r.m["bus"]["ports"];
  const json& ddr = r.m["ddr"];
  const double t = r.m["sim_time_s"].get<double>();
  uint64_t bytes = 0, transactions = 0, reads = 0, writes = 0;
  for (const auto& [name, master] : masters.items()) {
    bytes += master["bytes"].get<uint64_t>();
    transactions += master["transactions"].get<uint64_t>();
    reads += master["reads"].get<uint64_t>();
    writes += master["writes"].get<uint64_t>();
    EXPECT_EQ(master["errors"], 0) << name;
    EXPECT_EQ(master["latency_ns"]["count"], master["transactions"]) << name;
    EXPECT_NEAR(master["bandwidth_MBps"].get<double>(),
                static_cast<double>(master["bytes"].get<uint64_t>()) / t / 1e6, 1e-9)
        << name;
  }
  EXPECT_EQ(ddr["bytes"], bytes);
  EXPECT_EQ(ddr["transactions"], transactions);
  EXPECT_EQ(ddr["reads"], reads);
  EXPECT_EQ(ddr["writes"], writes);
  EXPECT_NEAR(ddr["bandwidth_MBps"].get<double>(), static_cast<double>(bytes) / t / 1e6, 1e-9);
  const vp::DdrConfig& d = r.s.platform.ddr;
  EXPECT_DOUBLE_EQ(ddr["peak_MBps"].get<double>(),
                   static_cast<double>(d.width_bits / 8 * d.transfers_per_clock) *
                       static_cast<double>(d.clock.hz) / 1e6);
  // One REF per tREFI of simulated time.
  const vp::ClockDomain ddr_clock("ddr", d.clock);
  const uint64_t cycles = ddr_clock.edge_at_or_before(sc_core::sc_time(t, sc_core::SC_SEC));
  EXPECT_NEAR(ddr["refreshes"].get<double>(), static_cast<double>(cycles / d.timing.t_refi), 1.0);
  // Row outcomes: one per request here (no burst crosses a row).
  const uint64_t rows = ddr["row_hits"].get<uint64_t>() + ddr["row_misses"].get<uint64_t>() +
                        ddr["row_closed"].get<uint64_t>();
  EXPECT_EQ(rows, transactions);
  EXPECT_DOUBLE_EQ(
      ddr["row_hit_rate"].get<double>(),
      static_cast<double>(ddr["row_hits"].get<uint64_t>()) / static_cast<double>(rows));
  // Utilisation: the data bus moves a whole BL8 burst for any part of one,
  // so it lies between the bytes at the peak rate and every request's
  // bursts (a misaligned one touches one more).
  const double burst_bytes = static_cast<double>(d.timing.burst_bytes());
  const double low = static_cast<double>(bytes) / (ddr["peak_MBps"].get<double>() * 1e6) / t;
  double high_bursts = 0;
  for (const auto& [name, master] : masters.items()) {
    const double per = static_cast<double>(master["bytes"].get<uint64_t>()) /
                       static_cast<double>(master["transactions"].get<uint64_t>());
    high_bursts += (std::ceil(per / burst_bytes) + 1) * master["transactions"].get<double>();
  }
  const double high = high_bursts * static_cast<double>(d.timing.burst_length / 2) /
                      static_cast<double>(d.clock.hz) / t;
  EXPECT_GE(ddr["utilization"].get<double>(), low);
  EXPECT_LE(ddr["utilization"].get<double>(), high);
  // Each master's bytes at its interconnect port and at the DDR port behind it.
  auto port_of = [&](const char* component) {
    if (std::string(component) == "vdma") return r.s.device<vp::VdmaConfig>("vdma").port;
    return r.s.device<vp::DmaConfig>("dma").port;
  };
  for (const char* master : {"vdma", "dma"}) {
    const std::string port = port_of(master);
    const uint64_t written = masters[master]["bytes"].get<uint64_t>();
    EXPECT_EQ(ports[port]["write_bytes"], written) << master;
    EXPECT_EQ(ports[port]["read_bytes"], 0) << master;
    std::string ddr_port;
    for (const auto& p : r.s.platform.bus.ports)
      if (p.name == port) ddr_port = p.ddr_port;
    EXPECT_EQ(ddr["ports"][ddr_port]["write"]["bytes"], written) << master;
    EXPECT_EQ(ddr["ports"][ddr_port]["write"]["transactions"], masters[master]["transactions"]);
    EXPECT_EQ(ddr["ports"][ddr_port]["write"]["queue_wait_ns"]["count"],
              masters[master]["transactions"]);
  }
  // hp0's W channel: every VDMA burst holds it for its beats (128-byte
  // bursts of 8-byte beats, aligned) at the port clock.
  const vp::BusPortConfig* hp = nullptr;
  for (const auto& p : r.s.platform.bus.ports)
    if (p.name == port_of("vdma")) hp = &p;
  ASSERT_NE(hp, nullptr);
  const double beats = static_cast<double>(masters["vdma"]["bytes"].get<uint64_t>()) /
                       static_cast<double>(hp->width_bits / 8);
  const json& hp_figures = ports[hp->name];
  EXPECT_NEAR(hp_figures["write_utilization"].get<double>(),
              beats / static_cast<double>(hp->clock.hz) / t, 1e-9);
  EXPECT_EQ(hp_figures["read_utilization"], 0.0);
  EXPECT_EQ(hp_figures["utilization"], hp_figures["write_utilization"]);
}
