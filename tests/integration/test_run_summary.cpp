// The summary `slamvp run` prints after "run directory:" (vp/top/run_summary.h):
// for every scenario of scenarios/ (2 frames at most), each figure it shows is
// read back from the text and compared with metrics.json, to the digits printed;
// -q leaves it out; a failed run prints none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/process.h"
#include "tests/support/scenario_run.h"
#include "tests/support/shared_data.h"

namespace {

using nlohmann::json;

// The summary's lines by label (a label's continuation lines appended).
std::map<std::string, std::vector<std::string>> summary_lines(const std::string& out) {
  std::map<std::string, std::vector<std::string>> lines;
  std::istringstream in(out);
  std::string text, label;
  bool in_summary = false;
  while (std::getline(in, text)) {
    if (text.rfind("run directory: ", 0) == 0) {
      in_summary = true;
      continue;
    }
    if (!in_summary) continue;
    if (text.size() > 15 && text[0] != ' ') label = text.substr(0, text.find(' '));
    lines[label].push_back(text.substr(std::min<size_t>(15, text.size())));
  }
  return lines;
}

double at(const json& j, std::initializer_list<const char*> path) {
  const json* node = &j;
  for (const char* k : path) node = &node->at(k);
  return node->get<double>();
}

// `printed` is `value` written with `decimals` decimals.
void expect_printed(const std::string& printed, double value, int decimals,
                    const std::string& what) {
  EXPECT_LE(std::fabs(std::stod(printed) - value), 0.5 * std::pow(10.0, -decimals) + 1e-9)
      << what << ": printed " << printed << ", metrics.json " << value;
}

// The fields `{}` of `pattern` in `text`: the literal text before the first
// field is searched for (an empty one anchors at the start), each field runs to
// the next literal, the last to the end of its word. No std::regex: GCC 12's
// <regex> trips -Werror=maybe-uninitialized in the sanitizer build.
std::vector<std::string> match(const std::string& text, const std::string& pattern) {
  std::vector<std::string> literals;
  for (size_t from = 0;;) {
    const size_t hole = pattern.find("{}", from);
    literals.push_back(pattern.substr(from, hole == std::string::npos ? hole : hole - from));
    if (hole == std::string::npos) break;
    from = hole + 2;
  }
  std::vector<std::string> fields;
  size_t pos = literals[0].empty() ? 0 : text.find(literals[0]);
  bool ok = pos != std::string::npos;
  if (ok) pos += literals[0].size();
  for (size_t i = 1; ok && i < literals.size(); ++i) {
    const size_t end = literals[i].empty() ? std::min(text.find(' ', pos), text.size())
                                           : text.find(literals[i], pos);
    ok = end != std::string::npos && end > pos;
    if (ok) {
      fields.push_back(text.substr(pos, end - pos));
      pos = end + literals[i].size();
    }
  }
  if (!ok) {
    ADD_FAILURE() << "'" << text << "' does not match " << pattern;
    return std::vector<std::string>(10, "0");
  }
  return fields;
}

void expect_summary_agrees(const std::string& out, const json& m) {
  auto lines = summary_lines(out);
  ASSERT_TRUE(lines.count("run")) << out;
  EXPECT_NE(lines["run"][0].find(m["scenario"].get<std::string>() + ": ok"), std::string::npos)
      << lines["run"][0];
  const json& f = m["frames"];
  {
    const auto g = match(lines.at("frames")[0], "{} done, {} skipped of {} started");
    EXPECT_EQ(std::stoull(g[0]), f["count"].get<uint64_t>());
    EXPECT_EQ(std::stoull(g[1]), f["skipped"].get<uint64_t>());
    EXPECT_EQ(std::stoull(g[2]), f["started"].get<uint64_t>());
    const bool fps_printed = lines.at("frames")[0].find(" fps") != std::string::npos;
    EXPECT_EQ(fps_printed, !f["fps"].is_null());
    if (fps_printed) expect_printed(match(lines["frames"][0], "; {} fps")[0], f["fps"], 3, "fps");
  }
  EXPECT_EQ(lines.count("latency") == 1, !f["latency_ms"]["p50"].is_null());
  if (lines.count("latency")) {
    const auto g = match(lines["latency"][0], "p50 {} ms, p99 {} ms, max {} ms");
    expect_printed(g[0], at(f, {"latency_ms", "p50"}), 3, "latency p50");
    expect_printed(g[1], at(f, {"latency_ms", "p99"}), 3, "latency p99");
    expect_printed(g[2], at(f, {"latency_ms", "max"}), 3, "latency max");
  }
  EXPECT_EQ(lines.count("period") == 1, !f["period_ms"]["mean"].is_null());
  if (lines.count("period")) {
    const auto g = match(lines["period"][0], "mean {} ms, std {} ms, p99 {} ms");
    expect_printed(g[0], at(f, {"period_ms", "mean"}), 3, "period mean");
    expect_printed(g[1], at(f, {"period_ms", "std"}), 3, "period std");
    expect_printed(g[2], at(f, {"period_ms", "p99"}), 3, "period p99");
  }
  const bool ate =
      m.contains("slam") && m["slam"].contains("ate_m") && !m["slam"]["ate_m"].is_null();
  EXPECT_EQ(lines.count("ate") == 1, ate);
  if (ate) {
    const auto g = match(lines["ate"][0], "rmse {} mm");
    expect_printed(g[0], at(m, {"slam", "ate_m", "rmse"}) * 1e3, 3, "ate rmse");
  }
  EXPECT_EQ(lines.count("cpu") == 1, m.contains("cpu") && m["cpu"].contains("idle_fraction"));
  if (lines.count("cpu")) {
    const auto g = match(lines["cpu"][0], "busy {} %, {} M instructions");
    expect_printed(g[0], (1 - at(m, {"cpu", "idle_fraction"})) * 100, 2, "cpu busy");
    expect_printed(g[1], at(m, {"cpu", "instructions"}) * 1e-6, 3, "instructions");
  }
  {
    const auto g = match(lines.at("ddr")[0], "{} MB/s, {} % busy");
    expect_printed(g[0], at(m, {"ddr", "bandwidth_MBps"}), 3, "ddr MB/s");
    expect_printed(g[1], at(m, {"ddr", "utilization"}) * 100, 2, "ddr busy");
    if (m["ddr"].contains("row_hit_rate") && !m["ddr"]["row_hit_rate"].is_null()) {
      const auto h = match(lines["ddr"][0], "row hits {} %");
      expect_printed(h[0], at(m, {"ddr", "row_hit_rate"}) * 100, 2, "row hits");
    }
  }
  // Every port, in metrics.json's order, under the header line.
  const std::vector<std::string>& bus = lines.at("bus");
  ASSERT_EQ(bus.size(), m["bus"]["ports"].size() + 1);
  size_t row = 1;
  for (const auto& [name, p] : m["bus"]["ports"].items()) {
    // A port's row: its name, busy % and MB/s, three words.
    std::istringstream words(bus[row++]);
    std::vector<std::string> g(std::istream_iterator<std::string>(words),
                               std::istream_iterator<std::string>{});
    ASSERT_EQ(g.size(), 3u) << words.str();
    EXPECT_EQ(g[0], name);
    expect_printed(g[1], at(p, {"utilization"}) * 100, 2, name + " busy");
    expect_printed(g[2], at(p, {"bandwidth_MBps"}), 3, name + " MB/s");
  }
  // The busiest master: the one that moved the most bytes.
  std::string busiest;
  double most = 0;
  const json masters = m["bus"].contains("masters") ? m["bus"]["masters"] : json::object();
  for (const auto& [name, master] : masters.items()) {
    if (master["bytes"].get<double>() > most) {
      most = master["bytes"];
      busiest = name;
    }
  }
  EXPECT_EQ(lines.count("busiest") == 1, !busiest.empty());
  if (!busiest.empty()) {
    const auto g = match(lines["busiest"][0], "{}: {} MB/s");
    EXPECT_EQ(g[0], busiest);
    expect_printed(g[1], at(m, {"bus", "masters", busiest.c_str(), "bandwidth_MBps"}), 3,
                   "busiest MB/s");
  }
  const bool features =
      m.contains("fast_brief") && !m["fast_brief"]["features_per_frame"]["mean"].is_null();
  EXPECT_EQ(lines.count("fast_brief") == 1, features);
  if (features) {
    const auto g = match(lines.at("fast_brief")[0], "{} features a frame");
    expect_printed(g[0], at(m, {"fast_brief", "features_per_frame", "mean"}), 2, "features");
  }
  if (m.contains("vdma")) {
    const auto g = match(lines.at("vdma")[0], "{} frames written, {} lines dropped");
    EXPECT_EQ(std::stod(g[0]), at(m, {"vdma", "frames"}));
    EXPECT_EQ(std::stod(g[1]), at(m, {"vdma", "dropped_lines"}));
  }
}

struct Outcome {
  std::string name, skip;
  test::RunResult run;
};

}  // namespace

TEST(RunSummary, EveryScenarioPrintsOneThatAgreesWithItsMetrics) {
  std::vector<std::string> names;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(SLAMVP_SOURCE_DIR) + "/scenarios"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  ASSERT_GT(names.size(), 30u);
  const bool have_data = std::filesystem::is_directory(test::shared_images());
  std::vector<Outcome> outcomes(names.size());
  // Two at a time: the suite's machine has two cores.
  for (size_t first = 0; first < names.size(); first += 2) {
    std::vector<std::future<void>> running;
    for (size_t i = first; i < std::min(first + 2, names.size()); ++i) {
      running.push_back(std::async(std::launch::async, [&, i] {
        Outcome& o = outcomes[i];
        o.name = names[i];
        const std::string file = test::scenario_file(o.name);
        if (!have_data && test::read_file(file).find("shared/data") != std::string::npos) {
          o.skip = "needs ../shared/data";
          return;
        }
        const std::string dir = test::fresh_directory("summary_" + o.name);
        o.run.dir = dir + "/run";
        o.run.result = test::run_process(
            {SLAMVP_BINARY, "run", file, "--out", o.run.dir, "--set", "run.frames=2"});
      }));
    }
    for (auto& r : running) r.get();
  }
  int checked = 0;
  for (const Outcome& o : outcomes) {
    SCOPED_TRACE(o.name);
    if (!o.skip.empty()) {
      if (test::shared_data_required()) ADD_FAILURE() << o.skip << " and SLAMVP_REQUIRE_DATA=1";
      std::printf("%s: skipped (%s)\n", o.name.c_str(), o.skip.c_str());
      continue;
    }
    if (o.run.result.exit_code != 0) {
      // A run that fails (cpu_fault's firmware fault) prints no summary.
      EXPECT_EQ(o.run.result.out.find("run directory:"), std::string::npos) << o.run.result.out;
      continue;
    }
    try {
      expect_summary_agrees(o.run.result.out, test::json_file(o.run.dir + "/metrics.json"));
    } catch (const std::exception& e) {
      ADD_FAILURE() << "the summary or metrics.json is not as expected: " << e.what() << "\n"
                    << o.run.result.out;
    }
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

TEST(RunSummary, QuietLeavesOnlyTheRunDirectory) {
  const test::RunResult r =
      test::run_scenario(test::scenario_file("platform_traffic"), "summary_quiet");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.err;
  EXPECT_EQ(r.result.out, "run directory: " + r.dir + "\n");
}
