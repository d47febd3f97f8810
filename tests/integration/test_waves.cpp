// waves.vcd (run.vcd): read back by a small VCD parser (IEEE 1364 §18) and
// checked against the trace's interrupt instants, the GIC's acknowledge
// rule and the camera's line timing derived from its clock.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/process.h"

using nlohmann::json;

namespace {

const std::string kScenarios = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/";

// Each signal's value changes, by its dotted name: (time in ps, value).
using Changes = std::map<std::string, std::vector<std::pair<uint64_t, uint64_t>>>;

Changes parse_vcd(const std::string& text) {
  std::istringstream in(text);
  std::map<std::string, std::string> name_of;  // id -> dotted name
  std::vector<std::string> scopes;
  Changes changes;
  std::string token;
  uint64_t now = 0;
  bool definitions = true;
  while (in >> token) {
    if (definitions) {
      if (token == "$scope") {
        std::string kind, name, end;
        in >> kind >> name >> end;
        scopes.push_back(name);
      } else if (token == "$upscope") {
        in >> token;
        scopes.pop_back();
      } else if (token == "$var") {
        std::string kind, width, id, name, end;
        in >> kind >> width >> id >> name >> end;
        std::string full;
        for (const std::string& s : scopes) full += s + ".";
        name_of[id] = full + name;
      } else if (token == "$enddefinitions") {
        in >> token;
        definitions = false;
      }
      continue;
    }
    if (token[0] == '#') {
      now = std::stoull(token.substr(1));
    } else if (token[0] == 'b') {
      std::string id;
      in >> id;
      changes[name_of.at(id)].emplace_back(now, std::stoull(token.substr(1), nullptr, 2));
    } else if (token[0] == '0' || token[0] == '1') {
      changes[name_of.at(token.substr(1))].emplace_back(now, token[0] - '0');
    }  // $dumpvars / $end
  }
  return changes;
}

std::vector<uint64_t> edges(const Changes& c, const std::string& name, uint64_t to) {
  std::vector<uint64_t> out;
  const auto it = c.find(name);
  if (it == c.end()) return out;
  for (size_t i = 1; i < it->second.size(); ++i)
    if (it->second[i].second == to && it->second[i - 1].second != to)
      out.push_back(it->second[i].first);
  return out;
}

}  // namespace

TEST(Waves, TheGicsPendingEdgesAreTheTracesInterruptInstantsAndAnAckMovesPendingToActive) {
  const std::string dir = test::fresh_directory("waves-irq");
  const auto r = test::run_process({SLAMVP_BINARY, "run", kScenarios + "cpu_timer_irq.yaml",
                                    "--out", dir + "/run", "-q", "--set", "run.vcd=[\"gic.*\"]",
                                    "--set", "run.trace.categories=[irq]"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Changes c = parse_vcd(test::read_file(dir + "/run/waves.vcd"));
  EXPECT_EQ(c.count("camera.frame_valid"), 0u);  // not selected
  // The trace's instants for the global timer's input (27), in ns (the
  // trace writes microseconds with the nanoseconds, the picoseconds cut off).
  std::vector<uint64_t> instants;
  const json trace = json::parse(test::read_file(dir + "/run/trace.json"));
  for (const json& e : trace["traceEvents"])
    if (e["ph"] == "i" && e["name"] == "irq 27")
      instants.push_back(static_cast<uint64_t>(std::llround(e["ts"].get<double>() * 1e3)));
  ASSERT_GE(instants.size(), 5u);  // periodic, every 100 us
  const std::vector<uint64_t> rises = edges(c, "gic.irq27.pending", 1);
  ASSERT_EQ(rises.size(), instants.size());  // each raise finds the input idle: its own edge
  for (size_t i = 0; i < rises.size(); ++i) EXPECT_EQ(rises[i] / 1000, instants[i]) << i;
  // The CPU acknowledges (reads ACK): pending falls and active rises at that
  // instant; EOI ends active later; the CPU's IRQ line rises with each raise.
  const std::vector<uint64_t> acks = edges(c, "gic.irq27.pending", 0);
  EXPECT_EQ(acks, edges(c, "gic.irq27.active", 1));
  const std::vector<uint64_t> eois = edges(c, "gic.irq27.active", 0);
  ASSERT_EQ(acks.size(), eois.size());
  for (size_t i = 0; i < acks.size(); ++i) {
    EXPECT_GT(acks[i], rises[i]);
    EXPECT_GT(eois[i], acks[i]);
  }
  EXPECT_EQ(edges(c, "gic.cpu_irq", 1), rises);
  // Another input never moves.
  EXPECT_TRUE(edges(c, "gic.irq5.pending", 1).empty());
}

TEST(Waves, TheCamerasLineValidFollowsItsPixelClockAndTheFileIsTheSameEachRun) {
  const std::string dir = test::fresh_directory("waves-camera");
  std::string text[2];
  for (int run = 0; run < 2; ++run) {
    const std::string out = dir + "/run" + std::to_string(run);
    const auto r =
        test::run_process({SLAMVP_BINARY, "run", kScenarios + "camera_vga.yaml", "--out", out, "-q",
                           "--set", "run.frames=2", "--set", "run.vcd=[\"camera.*\", \"bus.*\"]"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    text[run] = test::read_file(out + "/waves.vcd");
  }
  EXPECT_EQ(text[0], text[1]);
  const Changes c = parse_vcd(text[0]);
  // 640 active of 800 pixels a line at 25.175 MHz: edges at round(n * 10^12 / f) ps.
  const double ps_per_pixel = 1e12 / 25175000.0;
  const std::vector<uint64_t> up = edges(c, "camera.line_valid", 1),
                              down = edges(c, "camera.line_valid", 0);
  ASSERT_GE(up.size(), 2 * 480u - 1);  // the first rise is the $dumpvars value or an edge
  ASSERT_GE(down.size(), 2 * 480u);
  for (size_t i = 1; i < up.size(); ++i) {
    const double period = static_cast<double>(up[i] - up[i - 1]);
    if (std::fabs(period - 800 * ps_per_pixel) > 1.0) {
      // Between frames: the vertical blanking, 45 lines more.
      EXPECT_NEAR(period, (800 * 46) * ps_per_pixel, 1.0) << "line " << i;
    }
  }
  for (const uint64_t t : down) {
    const auto rise = std::upper_bound(up.begin(), up.end(), t);
    if (rise == up.begin()) continue;  // the first line rose at time 0
    EXPECT_NEAR(static_cast<double>(t - *(rise - 1)), 640 * ps_per_pixel, 1.0);
  }
  // The frame: 480 lines of 800 pixels from its first pixel to its read-out's end.
  EXPECT_GE(edges(c, "camera.frame_valid", 0).size(), 2u);
  EXPECT_FALSE(c.at("bus.hp0.writes_outstanding").empty());  // the VDMA's bursts
}

TEST(Waves, APatternThatMatchesNoSignalIsAnErrorNamingTheKey) {
  const std::string dir = test::fresh_directory("waves-bad");
  const auto r = test::run_process({SLAMVP_BINARY, "run", kScenarios + "cpu_hello.yaml", "--out",
                                    dir + "/run", "-q", "--set", "run.vcd=[\"gic.*\", \"gpu.*\"]"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("run.vcd.1: 'gpu.*' matches no signal of this platform (gic.irq0.pending"),
            std::string::npos)
      << r.err;
}
