// What one SystemC process activation costs on this host (Google Benchmark):
// the floor under any model built of SystemC processes. A timing model that
// wakes P processes per bus transaction cannot simulate faster than P times
// this per transaction, whatever the processes do. Three kinds:
//   thread_timed:  an SC_THREAD in wait(1 ns), alone;
//   method_timed:  an SC_METHOD re-armed with next_trigger(1 ns), alone;
//   thread_events: two SC_THREADs that wake each other by events, a delta
//                  notification one way and a 1 ns timed one back (the way
//                  the bus's stages hand a burst on).
// SystemC allows one elaboration per process: every process is built once;
// each benchmark enables its kind and advances the same simulation.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <systemc>

namespace {

enum class Kind { kNone, kThreadTimed, kMethodTimed, kThreadEvents };

struct Activations : sc_core::sc_module {
  Kind kind = Kind::kNone;
  uint64_t count = 0;  // activations that did the kind's work
  sc_core::sc_event enabled, ping, pong;

  SC_HAS_PROCESS(Activations);
  explicit Activations(sc_core::sc_module_name name) : sc_module(name) {
    SC_THREAD(timed_thread);
    SC_METHOD(timed_method);
    sensitive << enabled;
    dont_initialize();
    SC_THREAD(ping_thread);
    SC_THREAD(pong_thread);
  }

  void start(Kind k) {
    kind = k;
    enabled.notify(sc_core::SC_ZERO_TIME);
  }

  void timed_thread() {
    while (true) {
      if (kind != Kind::kThreadTimed) {
        wait(enabled);
        continue;
      }
      wait(1, sc_core::SC_NS);
      ++count;
    }
  }
  void timed_method() {
    if (kind != Kind::kMethodTimed) return;  // back to its static sensitivity
    ++count;
    next_trigger(1, sc_core::SC_NS);
  }
  void ping_thread() {
    while (true) {
      if (kind != Kind::kThreadEvents) {
        wait(enabled);
        continue;
      }
      pong.notify(sc_core::SC_ZERO_TIME);
      wait(ping);
      ++count;
    }
  }
  void pong_thread() {
    while (true) {
      wait(pong);
      ++count;
      ping.notify(1, sc_core::SC_NS);
    }
  }
};

Activations& activations() {
  static Activations a("activations");
  return a;
}

void run(benchmark::State& state, Kind kind) {
  Activations& a = activations();
  a.start(kind);
  const uint64_t before = a.count;
  for (auto _ : state) sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_US));
  a.kind = Kind::kNone;
  sc_core::sc_start(sc_core::sc_time(2, sc_core::SC_NS));  // let the running kind stop
  state.counters["activations/s"] =
      benchmark::Counter(static_cast<double>(a.count - before), benchmark::Counter::kIsRate);
  state.counters["s/activation"] =
      benchmark::Counter(static_cast<double>(a.count - before),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ThreadTimedWait(benchmark::State& state) {
  run(state, Kind::kThreadTimed);
}
void BM_MethodNextTrigger(benchmark::State& state) {
  run(state, Kind::kMethodTimed);
}
void BM_ThreadsHandOverByEvents(benchmark::State& state) {
  run(state, Kind::kThreadEvents);
}
BENCHMARK(BM_ThreadTimedWait)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MethodNextTrigger)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThreadsHandOverByEvents)->Unit(benchmark::kMillisecond);

}  // namespace
