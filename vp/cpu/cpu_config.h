// The Cortex-A9 (scenario section platform.cpu).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

// The Cortex-A9 (an instruction-set simulator), present when a firmware is set.
// The CPU's cache model (cpu.memory_model: cache). Defaults: the Zynq's
// PL310 L2 controller, 512 KiB, 8 ways, 32-byte lines.
struct CacheConfig {
  ByteSize size{512 * 1024};
  uint64_t ways = 8;
  ByteSize line{32};
};

struct CpuConfig {
  Frequency clock{666666687};  // Zynq-7020 -1: 666.67 MHz
  double cpi = 1.0;            // cycles per instruction (the A9 issues up to two)
  uint64_t quantum_instructions = 10000;
  std::string memory_model = "dmi";
  CacheConfig cache;
  // Not 0: the run starts halted and waits for gdb on 127.0.0.1:gdb_port (vp/debug).
  uint64_t gdb_port = 0;
};

namespace config {
void bind(Binder& b, CacheConfig& c);
void bind(Binder& b, CpuConfig& c);
}  // namespace config

}  // namespace vp
