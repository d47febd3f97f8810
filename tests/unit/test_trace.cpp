#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/gzip.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/trace.h"
#include "vp/kernel/windowed.h"

using vp::ps_time;
using vp::TraceCategory;
using vp::Tracer;

namespace {
std::string temp_file(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("slamvp-trace-") + name + ".json"))
      .string();
}
nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST(Tracer, WritesChromeTraceEventsWithNanosecondTimestamps) {
  const std::string path = temp_file("basic");
  Tracer t;
  t.open(path,
         static_cast<uint32_t>(TraceCategory::Bus) | static_cast<uint32_t>(TraceCategory::Memory));
  const auto track = t.track("traffic", "gen \"0\"");
  t.complete(TraceCategory::Bus, track, "read", ps_time(1'234'567), ps_time(2'000'999),
             {{"bytes", 64}});
  t.instant(TraceCategory::Bus, track, "irq", ps_time(5'000'000));
  t.counter(TraceCategory::Memory, track, "ddr bandwidth", ps_time(10'000'000), {{"MBps", 12.5}});
  t.complete(TraceCategory::Camera, track, "filtered out", ps_time(0), ps_time(1));
  t.close();
  t.close();  // idempotent

  const nlohmann::json j = read_json(path);
  const auto& ev = j.at("traceEvents");
  ASSERT_EQ(ev.size(), 4u + 3u);  // 4 metadata + 3 events
  EXPECT_EQ(ev[0]["ph"], "M");
  EXPECT_EQ(ev[0]["name"], "process_name");
  EXPECT_EQ(ev[0]["args"]["name"], "traffic");
  EXPECT_EQ(ev[2]["name"], "thread_name");
  EXPECT_EQ(ev[2]["args"]["name"], "gen \"0\"");
  const auto& x = ev[4];
  EXPECT_EQ(x["ph"], "X");
  EXPECT_EQ(x["cat"], "bus");
  EXPECT_DOUBLE_EQ(x["ts"].get<double>(), 1.234);   // 1234.567 ns truncated to 1234 ns
  EXPECT_DOUBLE_EQ(x["dur"].get<double>(), 0.766);  // 2000 ns - 1234 ns
  EXPECT_EQ(x["args"]["bytes"], 64);
  EXPECT_EQ(ev[5]["ph"], "i");
  EXPECT_EQ(ev[6]["ph"], "C");
  EXPECT_DOUBLE_EQ(ev[6]["args"]["MBps"].get<double>(), 12.5);
}

TEST(Tracer, NamesWithQuotesBackslashesAndControlCharactersReadBack) {
  const std::string path = temp_file("escapes");
  Tracer t;
  t.open(path, static_cast<uint32_t>(TraceCategory::Bus));
  const auto track = t.track("p", "t");
  const std::vector<std::string> names = {"plain", "\"q\" at both ends\"", "back\\slash",
                                          "tab\tnew\nline\x01\x1f", ""};
  for (const std::string& n : names) t.instant(TraceCategory::Bus, track, n, ps_time(0));
  t.close();
  const nlohmann::json j = read_json(path);
  const auto& ev = j.at("traceEvents");
  ASSERT_EQ(ev.size(), 4u + names.size());
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(ev[4 + i]["name"], names[i]) << i;
}

TEST(Tracer, CategoriesOffWriteNothingButMetadata) {
  const std::string path = temp_file("off");
  Tracer t;
  t.open(path, 0);
  const auto track = t.track("p", "t");
  EXPECT_FALSE(t.on(TraceCategory::Bus));
  t.complete(TraceCategory::Bus, track, "x", ps_time(0), ps_time(1000));
  t.close();
  EXPECT_EQ(read_json(path).at("traceEvents").size(), 4u);
}

TEST(Tracer, TracksAreNumberedInCreationOrder) {
  Tracer t;
  const auto a = t.track("ddr", "data bus");
  const auto b = t.track("traffic", "g0");
  const auto c = t.track("traffic", "g1");
  const auto again = t.track("traffic", "g0");
  EXPECT_EQ(a.pid, 1);
  EXPECT_EQ(b.pid, 2);
  EXPECT_EQ(c.pid, 2);
  EXPECT_EQ(b.tid, 1);
  EXPECT_EQ(c.tid, 2);
  EXPECT_EQ(again.tid, b.tid);
}

TEST(WindowedActivity, SplitsIntervalsExactlyAcrossWindows) {
  const std::string path = temp_file("windows");
  Tracer t;
  t.open(path, static_cast<uint32_t>(TraceCategory::Memory));
  vp::WindowedActivity w(1'000'000, true);  // 1 us windows, recorded
  w.attach(t, TraceCategory::Memory, t.track("ddr", "data bus"), "ddr");
  // 500 ns in window 0 and 250 ns in window 1, 300 bytes spread evenly.
  w.add(500'000, 1'250'000, 300);
  // window 3 fully busy with 1000 bytes
  w.add(3'000'000, 4'000'000, 1000);
  w.emit(10'000'000);
  t.close();
  const auto ev = read_json(path).at("traceEvents");
  std::vector<std::tuple<double, std::string, double>> counters;
  for (const auto& e : ev) {
    if (e["ph"] != "C") continue;
    const double v = e["args"].contains("MBps") ? e["args"]["MBps"].get<double>()
                                                : e["args"]["busy"].get<double>();
    counters.emplace_back(e["ts"].get<double>(), e["name"].get<std::string>(), v);
  }
  ASSERT_EQ(counters.size(), 10u);
  EXPECT_EQ(counters[0],
            std::make_tuple(0.0, std::string("ddr bandwidth"), 200.0));  // 200 B in 1 us
  EXPECT_EQ(counters[1], std::make_tuple(0.0, std::string("ddr utilization"), 0.5));
  EXPECT_EQ(counters[2], std::make_tuple(1.0, std::string("ddr bandwidth"), 100.0));
  EXPECT_EQ(counters[3], std::make_tuple(1.0, std::string("ddr utilization"), 0.25));
  EXPECT_EQ(counters[4], std::make_tuple(2.0, std::string("ddr bandwidth"), 0.0));  // idle gap
  EXPECT_EQ(counters[6], std::make_tuple(3.0, std::string("ddr bandwidth"), 1000.0));
  EXPECT_EQ(counters[7], std::make_tuple(3.0, std::string("ddr utilization"), 1.0));
  EXPECT_EQ(counters[8], std::make_tuple(4.0, std::string("ddr bandwidth"), 0.0));  // back to idle
}

namespace {
// Adds, every microsecond for 40 us, 500 ns of activity starting then (as a
// bus does: now or later), to 1 us windows attached to a counter track.
struct ActivityDuringARun : sc_core::sc_module {
  vp::WindowedActivity& activity;
  std::string error;
  ActivityDuringARun(sc_core::sc_module_name n, vp::WindowedActivity& a)
      : sc_module(n), activity(a) {
    SC_HAS_PROCESS(ActivityDuringARun);
    SC_THREAD(run);
  }
  void run() {
    for (uint64_t us = 0; us < 40; ++us) {
      const uint64_t now = us * 1'000'000;
      activity.add(now, now + 500'000, 50);
      wait(sc_core::sc_time(1, sc_core::SC_US));
    }
    // Long after: an interval in a window written during the run.
    try {
      activity.add(3'000'000, 3'100'000, 1);
    } catch (const std::logic_error& e) {
      error = e.what();
    }
  }
};
}  // namespace

TEST(WindowedActivity, WindowsAreWrittenDuringTheRunInTimeOrderAndAreFinal) {
  // Keeping every window until the end of the run would make memory grow
  // with simulated time while tracing, so a window is written once the run
  // is two windows past it; the counters are the same.
  const std::string path = temp_file("windows-streamed");
  Tracer t;
  t.open(path, static_cast<uint32_t>(TraceCategory::Memory));
  vp::WindowedActivity w(1'000'000, true);
  w.attach(t, TraceCategory::Memory, t.track("ddr", "data bus"), "ddr");
  ActivityDuringARun module("activity", w);
  sc_core::sc_start(sc_core::sc_time(45, sc_core::SC_US));
  w.emit(45'000'000);
  t.close();
  EXPECT_NE(module.error.find("counter 'ddr': activity at 3000000 ps, in a window already written"),
            std::string::npos)
      << module.error;
  std::vector<double> bandwidth_at;
  const nlohmann::json trace = read_json(path);
  for (const auto& e : trace.at("traceEvents")) {
    if (e["ph"] != "C" || e["name"] != "ddr bandwidth") continue;
    bandwidth_at.push_back(e["ts"].get<double>());
    // 50 bytes in each 1 us window (50 MB/s), then back to idle at 40 us.
    EXPECT_DOUBLE_EQ(e["args"]["MBps"].get<double>(), e["ts"].get<double>() < 40 ? 50.0 : 0.0);
  }
  ASSERT_EQ(bandwidth_at.size(), 41u);
  for (size_t i = 0; i < bandwidth_at.size(); ++i) EXPECT_EQ(bandwidth_at[i], double(i));
}

namespace {
// Events enough for several of the tracer's 1 MiB blocks, the same each call.
void write_many_events(Tracer& t, const std::string& path, Tracer::Format format) {
  t.open(path, static_cast<uint32_t>(TraceCategory::Bus), format);
  const auto track = t.track("dma", "s2mm");
  for (uint64_t i = 0; i < 40000; ++i)
    t.complete(TraceCategory::Bus, track, i % 3 ? "write" : "read", ps_time(i * 1'000'000),
               ps_time(i * 1'000'000 + 640'000),
               {{"addr", i * 128}, {"wait_ns", 0.125 * static_cast<double>(i)}});
  t.close();
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

// run.trace.format: json.gz is the JSON trace, gzip-compressed: the same
// text once decompressed, the same compressed bytes run after run.
TEST(Tracer, GzipFormatIsTheJsonTraceCompressedTheSameEachTime) {
  const std::string plain = temp_file("many"), gz1 = plain + ".1.gz", gz2 = plain + ".2.gz";
  for (const auto& [path, format] :
       {std::pair{plain, Tracer::Format::Json}, std::pair{gz1, Tracer::Format::JsonGz},
        std::pair{gz2, Tracer::Format::JsonGz}}) {
    Tracer t;  // a run's tracer: opened once
    write_many_events(t, path, format);
  }
  const std::string json = bytes_of(plain);
  ASSERT_GT(json.size(), 3u << 20);  // several blocks through the writer thread
  EXPECT_EQ(test::gunzip_file(gz1), json);
  EXPECT_EQ(bytes_of(gz1), bytes_of(gz2));
  EXPECT_EQ(read_json(plain).at("traceEvents").size(), 4u + 40000u);  // 4 metadata
}

TEST(Tracer, GzipTraceThatCannotBeCreatedNamesTheFile) {
  Tracer t;
  try {
    t.open("/nonexistent-dir/trace.json.gz", 0, Tracer::Format::JsonGz);
    FAIL() << "open should fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/trace.json.gz: cannot create"),
              std::string::npos);
  }
}
