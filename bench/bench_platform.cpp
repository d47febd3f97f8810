// Host speed of the platform's building blocks (Google Benchmark). Speeds are
// measured here, never asserted in tests. SystemC allows one elaboration per
// process, so the simulation benchmark elaborates once and each iteration
// advances the same simulation by a fixed slice of simulated time.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <systemc>

#include "vp/kernel/report.h"
#include "vp/kernel/trace.h"
#include "vp/scenario/scenario.h"
#include "vp/top/platform.h"

namespace {

// The saturated two-master run of scenarios/contention_rr.yaml, built as
// `slamvp run` builds it: two AT masters with 8 reads in flight each, the
// AXI interconnect, the DDR3 controller with its queues, banks and refresh.
struct SaturatedPlatform {
  vp::Scenario scenario =
      vp::config::load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/contention_rr.yaml",
                                {"run.trace.categories=[]"});
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::FrameTable frames{tracer};
  vp::Platform platform{"top", scenario, stats, tracer, frames};
  uint64_t transactions() {
    const auto j = stats.to_json()["bus"]["masters"];
    return j["tg0"]["transactions"].get<uint64_t>() + j["tg1"]["transactions"].get<uint64_t>();
  }
};

void BM_SaturatedTwoMasterRun(benchmark::State& state) {
  static SaturatedPlatform p;
  const uint64_t before = p.transactions();
  const double sim_before = sc_core::sc_time_stamp().to_seconds();
  for (auto _ : state) sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_US));
  const double simulated = static_cast<double>(p.transactions() - before);
  state.counters["sim_transactions/s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] = benchmark::Counter(
      sc_core::sc_time_stamp().to_seconds() - sim_before, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SaturatedTwoMasterRun)->Unit(benchmark::kMillisecond);

void BM_TraceCompleteEvents(benchmark::State& state) {
  vp::Tracer tracer;
  tracer.open("/dev/null", ~0u);
  const auto track = tracer.track("traffic", "bench");
  uint64_t t = 0;
  for (auto _ : state) {
    tracer.complete(vp::TraceCategory::Bus, track, "read", vp::ps_time(t), vp::ps_time(t + 33750),
                    {{"addr", "0x00100000"}, {"bytes", 64}, {"wait_ns", 1.875}});
    t += 40000;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TraceCompleteEvents);

void BM_LoadDefaultScenario(benchmark::State& state) {
  const std::string file = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/default.yaml";
  for (auto _ : state) benchmark::DoNotOptimize(vp::config::load_scenario(file));
}
BENCHMARK(BM_LoadDefaultScenario)->Unit(benchmark::kMicrosecond);

}  // namespace
