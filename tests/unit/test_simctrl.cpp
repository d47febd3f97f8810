// Sim control (vp/periph/simctrl): its register table, the software settings
// it serves, the exit, and reports handed over or refused with a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/support/csv.h"
#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/periph/simctrl/regs.h"
#include "vp/periph/simctrl/simctrl.h"
#include "vp/top/firmware_reports.h"

namespace {
// Distinct settings in every PARAM and PLATFORM register (doubles in two words).
constexpr std::array<uint32_t, SIMCTRL_PARAMS> kParams{
    20, 1,  12,         30,          3,           16,          64,          80,         100,
    12, 0,  0x40000000, 0x9999999Au, 0x3FB99999u, 0x8F5C28F6u, 0x3FEFF5C2u, 0,          0x3FE00000,
    1,  32, 0,          0x3FD00000,  0,           0x3FF00000,  0x7AE147AEu, 0x3FEFAE14u};
constexpr std::array<uint32_t, SIMCTRL_PLATFORMS> kPlatform{
    752,  480,       SIMCTRL_FORMAT_GREY8, 20000, 0x02000000, 0x1E000000, SIMCTRL_FORMAT_DEPTH16,
    5000, 0,         0x40806000,           0,     0x40806800, 0,          0x4073F800,
    0,    0x406DF000};
struct Bench : test::DeviceBench<vp::SimControl> {
  vp::SimControl& simctrl = device;
  Bench() : DeviceBench("simctrl", SIMCTRL_MAPPING_CORRELATE_SW, kParams, kPlatform) {}
};
}  // namespace

TEST(SimControl, RegistersFollowTheirTableWithTheScenariosSettings) {
  Bench b;
  std::map<uint32_t, uint32_t> settings{{SIMCTRL_MAPPING, SIMCTRL_MAPPING_CORRELATE_SW}};
  for (unsigned i = 0; i < SIMCTRL_PARAMS; ++i) settings[SIMCTRL_PARAM(i)] = kParams[i];
  for (unsigned i = 0; i < SIMCTRL_PLATFORMS; ++i) settings[SIMCTRL_PLATFORM(i)] = kPlatform[i];
  test::expect_register_table_behaviour(b.simctrl, b.cpu, settings);
}

TEST(SimControl, ExitEndsTheRunWithTheWrittenCode) {
  Bench b;
  int code = 0;
  b.simctrl.on_exit = [&](int c) { code = c; };
  b.cpu.write(SIMCTRL_EXIT, static_cast<uint32_t>(-3));
  EXPECT_EQ(code, -3);
}

TEST(SimControl, AReportCarriesItsRegistersAndTheFirmwaresTime) {
  Bench b;
  vp::SimControl::Report got{};
  b.simctrl.on_report = [&](const vp::SimControl::Report& r) {
    got = r;
    return std::string();
  };
  b.cpu.write(SIMCTRL_REPORT_FRAME, 7);
  b.cpu.write(SIMCTRL_REPORT_ADDRESS, 0x1000);
  b.cpu.write(SIMCTRL_REPORT_COUNT, 42);
  b.cpu.write(SIMCTRL_REPORT_COMMIT, SIMCTRL_REPORT_TRACKS, sc_core::sc_time(5, sc_core::SC_US));
  EXPECT_EQ(got.kind, SIMCTRL_REPORT_TRACKS);
  EXPECT_EQ(got.frame, 7u);
  EXPECT_EQ(got.address, 0x1000u);
  EXPECT_EQ(got.count, 42u);
  EXPECT_EQ(got.at, sc_core::sc_time(5, sc_core::SC_US));
}

TEST(SimControl, ARefusedReportIsABusErrorWhoseReasonReachesTheInitiator) {
  Bench b;
  b.simctrl.on_report = [](const vp::SimControl::Report& r) {
    return "frame " + std::to_string(r.frame) + " has not started";
  };
  b.simctrl.on_frame_done = [](const vp::SimControl::FrameDone&) -> std::string {
    throw std::runtime_error("disk full");
  };
  uint32_t kind = SIMCTRL_REPORT_FEATURES;
  EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, SIMCTRL_REPORT_COMMIT, kind),
            tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_EQ(b.cpu.reason, "frame 0 has not started");
  uint32_t unknown = 9;
  EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, SIMCTRL_REPORT_COMMIT, unknown),
            tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_EQ(b.cpu.reason, "simctrl: unknown report kind 9");
  uint32_t processed = 1;
  EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, SIMCTRL_FRAME_DONE, processed),
            tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_EQ(b.cpu.reason, "simctrl: frame done: disk full");
}

TEST(SimControl, FrameDoneGivesFramesCsvThePoseTimeAtTheFirmwaresWrite) {
  // frames.csv t_pose_ns is the time of the firmware's FRAME_DONE write: the
  // CPU's local time, the bus access's annotated delay included. A frame
  // with a vision IP is done then; a skipped one (FRAME_DONE 0) never is.
  Bench b;
  vp::FrameTable& frames = b.shared.frames;
  // A device stands for the correlator: a vision IP (a software.mapping stage).
  const auto platform = [&](const std::string& name) -> const vp::Device* {
    return name == "correlator" ? &b.simctrl : nullptr;
  };
  vp::FirmwareReports reports(frames, b.shared.stats, 0, 1 << 20,
                              [](uint64_t, uint8_t*, unsigned) {}, platform, false, false, {}, {});
  b.simctrl.on_frame_done = [&](const vp::SimControl::FrameDone& f) {
    return reports.take_frame_done(f);
  };
  frames.start(0, sc_core::sc_time(1, sc_core::SC_US));
  frames.start(1, sc_core::sc_time(2, sc_core::SC_US));
  const sc_core::sc_time at = sc_core::sc_time(1234567, sc_core::SC_PS);
  b.cpu.write(SIMCTRL_FRAME, 0);
  b.cpu.write(SIMCTRL_FRAME_MATCHES, 17);
  b.cpu.write(SIMCTRL_FRAME_DONE, 1, at);
  b.cpu.write(SIMCTRL_FRAME, 1);
  b.cpu.write(SIMCTRL_FRAME_MATCHES, 0);
  b.cpu.write(SIMCTRL_FRAME_DONE, 0, at + at);
  const std::string csv = frames.csv();
  EXPECT_EQ(test::csv_cell(csv, 0, "t_pose_ns"), "1234.567");
  EXPECT_EQ(test::csv_cell(csv, 0, "processed"), "1");
  EXPECT_EQ(test::csv_cell(csv, 0, "matches"), "17");
  EXPECT_EQ(test::csv_cell(csv, 0, "t_done_ns"), "1234.567");
  EXPECT_EQ(test::csv_cell(csv, 0, "latency_ns"), "234.567");
  EXPECT_EQ(test::csv_cell(csv, 1, "processed"), "0");
  EXPECT_EQ(test::csv_cell(csv, 1, "t_done_ns"), "");
  EXPECT_EQ(frames.done_count(), 1u);
}

TEST(SimControl, AStageTakesTheTimeBetweenItsBeginAndEndWrites) {
  // With the HOOFR IPs, a stage's duration (the CPU's local times of its
  // two writes, their annotated delays included) goes to frames.csv's
  // NAME_ns and metrics' stages.NAME_ms; an end without a begin, an unknown
  // stage and a frame the camera has not started are refused.
  Bench b;
  vp::FrameTable& frames = b.shared.frames;
  vp::FirmwareReports::Options hoofr;
  hoofr.cpu_hz = 666666667;
  // A device stands for the HOOFR matcher.
  const auto platform = [&](const std::string& name) -> const vp::Device* {
    return name == "hoofr_match" ? &b.simctrl : nullptr;
  };
  vp::FirmwareReports reports(frames, b.shared.stats, 0, 1 << 20,
                              [](uint64_t, uint8_t*, unsigned) {}, platform, false, false, hoofr,
                              {});
  b.simctrl.on_stage = [&](const vp::SimControl::Stage& st) { return reports.take_stage(st); };
  frames.start(0, sc_core::sc_time(1, sc_core::SC_US));
  b.cpu.write(SIMCTRL_STAGE_BEGIN, SIMCTRL_STAGE_MATCH, sc_core::sc_time(1500, sc_core::SC_NS));
  b.cpu.write(SIMCTRL_STAGE_FRAME, 0);
  b.cpu.write(SIMCTRL_STAGE_END, SIMCTRL_STAGE_MATCH, sc_core::sc_time(4250, sc_core::SC_NS));
  EXPECT_EQ(test::csv_cell(frames.csv(), 0, "match_ns"), "2750");
  EXPECT_EQ(test::csv_cell(frames.csv(), 0, "extract_ns"), "");
  const nlohmann::json j = b.shared.stats.to_json();
  EXPECT_NEAR(j["stages"]["match_ms"]["mean"].get<double>(), 0.00275, 1e-12);
  uint32_t v = SIMCTRL_STAGE_EXTRACT;
  EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, SIMCTRL_STAGE_END, v),
            tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_NE(b.cpu.reason.find("stage 0 ends without a begin"), std::string::npos) << b.cpu.reason;
  v = SIMCTRL_STAGES;
  EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, SIMCTRL_STAGE_BEGIN, v),
            tlm::TLM_GENERIC_ERROR_RESPONSE);
  b.cpu.write(SIMCTRL_STAGE_BEGIN, SIMCTRL_STAGE_EXTRACT);
  b.cpu.write(SIMCTRL_STAGE_FRAME, 7);
  v = SIMCTRL_STAGE_EXTRACT;
  EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, SIMCTRL_STAGE_END, v),
            tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_NE(b.cpu.reason.find("the camera has not started it"), std::string::npos) << b.cpu.reason;
}

namespace {
// One pose report of frame 0 from a pose at DDR address 0x100, through a
// platform that does (`declared`) or does not accept poses; the reason.
std::string report_a_pose(bool declared, const simctrl_pose& pose) {
  Bench b;
  vp::FrameTable& frames = b.shared.frames;
  vp::FirmwareReports::Options h;
  h.poses = declared;
  vp::FirmwareReports reports(
      frames, b.shared.stats, 0, 1 << 20,
      [&](uint64_t, uint8_t* data, unsigned length) { std::memcpy(data, &pose, length); },
      [&](const std::string& name) -> const vp::Device* {
        return name == "correlator" ? &b.simctrl : nullptr;  // a vision IP
      },
      false, false, h, {});
  b.simctrl.on_report = [&](const vp::SimControl::Report& r) { return reports.take_report(r); };
  frames.start(0, sc_core::sc_time(1, sc_core::SC_US));
  std::string reason = "accepted";
  for (int twice = 0; twice < 2 && reason == "accepted"; ++twice) {
    b.cpu.write(SIMCTRL_REPORT_FRAME, 0);
    b.cpu.write(SIMCTRL_REPORT_ADDRESS, 0x100);
    b.cpu.write(SIMCTRL_REPORT_COUNT, 1);
    uint32_t kind = SIMCTRL_REPORT_POSE;
    if (b.cpu.access(tlm::TLM_WRITE_COMMAND, SIMCTRL_REPORT_COMMIT, kind) != tlm::TLM_OK_RESPONSE) {
      reason = b.cpu.reason;
    } else if (twice == 0) {
      EXPECT_EQ(test::csv_cell(frames.csv(), 0, "inliers"), std::to_string(pose.inliers));
    }
  }
  return reason;
}
}  // namespace

// A firmware reports poses only if it says so in its ELF
// (SLAMVP_REPORTS_POSES); then a frame has one pose, and a pose that is not
// finite is refused. (A bench a test: one SystemC elaboration a process.)
simctrl_pose a_pose() {
  simctrl_pose pose{};
  pose.frame = 0;
  pose.flags = SIMCTRL_POSE_SCALE_FREE;
  pose.inliers = 6;
  pose.rotation[0] = pose.rotation[4] = pose.rotation[8] = 1.0;
  return pose;
}

TEST(SimControl, APoseReportNeedsTheFirmwaresDeclaration) {
  EXPECT_NE(report_a_pose(false, a_pose())
                .find("the firmware does not declare pose reports (SLAMVP_REPORTS_POSES"),
            std::string::npos);
}

TEST(SimControl, AFrameHasOnePose) {
  EXPECT_NE(report_a_pose(true, a_pose()).find("the frame has a pose already"), std::string::npos);
}

TEST(SimControl, APoseThatIsNotFiniteIsRefused) {
  simctrl_pose pose = a_pose();
  pose.translation[1] = std::nan("");
  EXPECT_NE(report_a_pose(true, pose).find("the translation is not finite"), std::string::npos);
}
