// The trace marker (vp/periph/tracemark): its register table, and the
// firmware's phases as slices and instants on the CPU's track at the CPU's
// local time.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/periph/tracemark/regs.h"
#include "vp/periph/tracemark/tracemark.h"

namespace {
struct Bench : test::DeviceBench<vp::TraceMarker> {
  vp::TraceMarker& marker = device;
  // One file per test: ctest runs the tests of this file side by side.
  std::string path = (std::filesystem::temp_directory_path() /
                      (std::string("slamvp-tracemark-") +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".json"))
                         .string();
  Bench() : DeviceBench("tracemark", "cpu") {
    shared.tracer.open(path, static_cast<uint32_t>(vp::TraceCategory::Firmware));
  }
  void name(const std::string& text) {
    for (const char c : text) cpu.write(TRACEMARK_NAME, static_cast<uint8_t>(c));
  }
  nlohmann::json events() {
    shared.tracer.close();
    std::ifstream in(path);
    nlohmann::json all = nlohmann::json::parse(in)["traceEvents"], out = nlohmann::json::array();
    for (const auto& e : all)
      if (e["ph"] != "M") out.push_back(e);
    return out;
  }
};
}  // namespace

using test::us;

TEST(TraceMarker, RegistersFollowTheirTable) {
  Bench b;
  test::expect_register_table_behaviour(b.marker, b.cpu);
}

TEST(TraceMarker, BeginAndEndMakeASliceAtTheCpusLocalTimes) {
  Bench b;
  b.name("extract");
  b.cpu.write(TRACEMARK_BEGIN, 1, us(2));
  EXPECT_EQ(b.cpu.read(TRACEMARK_OPEN), 1u);
  b.name("tick");
  b.cpu.write(TRACEMARK_INSTANT, 9, us(3));
  b.cpu.write(TRACEMARK_END, 1, us(5));
  b.cpu.write(TRACEMARK_END, 2, us(6));  // no slice 2 open: nothing
  EXPECT_EQ(b.cpu.read(TRACEMARK_OPEN), 0u);
  b.name("left open");
  b.cpu.write(TRACEMARK_BEGIN, 3, us(7));
  b.marker.finish(us(8));
  const nlohmann::json e = b.events();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0]["name"], "tick");
  EXPECT_EQ(e[0]["ph"], "i");
  EXPECT_DOUBLE_EQ(e[0]["ts"].get<double>(), 3.0);
  EXPECT_EQ(e[1]["name"], "extract");
  EXPECT_DOUBLE_EQ(e[1]["ts"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(e[1]["dur"].get<double>(), 3.0);
  EXPECT_EQ(e[2]["name"], "left open");  // closed at the end of the run
  EXPECT_DOUBLE_EQ(e[2]["dur"].get<double>(), 1.0);
  EXPECT_EQ(e[2]["args"]["unclosed"], 1);
  // The CPU's figure counts the markers the firmware completed (not the one left open).
  EXPECT_EQ(b.shared.stats.to_json()["cpu"]["markers"], 2);
}
