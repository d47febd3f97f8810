// Host speed of the platform's building blocks (Google Benchmark). Speeds are
// measured here, never asserted in tests. SystemC allows one elaboration per
// process, so the simulation benchmark elaborates once and each iteration
// advances the same simulation by a fixed slice of simulated time.
#include <benchmark/benchmark.h>

#include <systemc>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "vp/bus/router.h"
#include "vp/config/loader.h"
#include "vp/kernel/report.h"
#include "vp/kernel/trace.h"
#include "vp/mem/fixed_latency_memory.h"
#include "vp/traffic/traffic_generator.h"

namespace {

// Two back-to-back 64-byte masters contending for the fixed-latency DDR
// through the address decoder: blocking b_transport plus a wait per access.
struct ContendedDdr {
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::Router bus{"bus"};
  vp::FixedLatencyMemory ddr;
  std::unique_ptr<vp::TrafficGenerator> a, b;
  ContendedDdr() : ddr("ddr", vp::DdrConfig{}, stats, "ddr", tracer, vp::Duration::from_us(10)) {
    bus.initiator_socket.bind(ddr.socket);
    bus.map(0, 0, vp::DdrConfig{}.size.bytes, "ddr");
    vp::TrafficConfig t;
    t.size = vp::ByteSize{1 << 20};
    t.name = "a";
    t.read_fraction = 0.5;
    a = std::make_unique<vp::TrafficGenerator>("a", t, 1, stats, tracer);
    t.name = "b";
    t.pattern = "random";
    b = std::make_unique<vp::TrafficGenerator>("b", t, 1, stats, tracer);
    a->socket.bind(bus.target_socket);
    b->socket.bind(bus.target_socket);
  }
  uint64_t transactions() {
    const auto j = stats.to_json()["bus"]["masters"];
    return j["a"]["transactions"].get<uint64_t>() + j["b"]["transactions"].get<uint64_t>();
  }
};

void BM_ContendedDdrTransactions(benchmark::State& state) {
  static ContendedDdr platform;
  const uint64_t before = platform.transactions();
  for (auto _ : state) sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_US));
  state.counters["transactions/s"] =
      benchmark::Counter(static_cast<double>(platform.transactions() - before), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ContendedDdrTransactions)->Unit(benchmark::kMillisecond);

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

int sc_main(int argc, char* argv[]) {
  vp::install_report_handler(true, false);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

int main(int argc, char* argv[]) {
  ::setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  return sc_core::sc_elab_and_sim(argc, argv);
}
