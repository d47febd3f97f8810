#include "cpu_config.h"

namespace vp::config {

void bind(Binder& b, CacheConfig& c) {
  b.value(field("size", c.size, "capacity (a power of two)").range(1024, 64ull << 20));
  b.value(field("ways", c.ways, "associativity (a power of two)").range(1, 64));
  b.value(field("line", c.line, "line size (a power of two; one burst on the CPU's port)")
              .range(8, 128));
}

void bind(Binder& b, CpuConfig& c) {
  b.value(field("clock", c.clock, "CPU clock").range(1e6, 5e9));
  b.value(field("cpi", c.cpi, "cycles per instruction: simulated time = instructions x cpi / clock")
              .range(0.1, 100));
  b.value(field("quantum_instructions", c.quantum_instructions,
                "instructions the ISS runs ahead of SystemC time before it synchronises")
              .range(100, 100000000));
  b.value(choice("memory_model", c.memory_model, {"dmi", "cache"},
                 "dmi: the CPU reads and writes DDR directly (no bus traffic, fastest); cache: "
                 "a cache model whose line fills and write-backs go over the bus"));
  bind_section(b, "cache", "the cache model (memory_model: cache)", c.cache);
  b.value(field("gdb_port", c.gdb_port,
                "0: no debugger; otherwise the run starts halted and waits for gdb "
                "(target remote :PORT) on 127.0.0.1:PORT")
              .range(0, 65535));
}

}  // namespace vp::config
