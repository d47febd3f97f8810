// Entry point of the benchmark binaries: libsystemc's kernel calls sc_main,
// which runs Google Benchmark (one elaboration per process, as in the tests).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <systemc>

#include "vp/kernel/report.h"

int sc_main(int argc, char* argv[]) {
  vp::install_report_handler(true, false);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// The kernel's banner would mix into the benchmark's table.
int main(int argc, char* argv[]) {
  ::setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  return sc_core::sc_elab_and_sim(argc, argv);
}
