// Trace categories: what `run.trace.categories` may name. Each category is a
// bit, so a component's "is this traced?" test is one AND with a mask.
// SystemC-free so the scenario layer can validate names.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vp {

enum class TraceCategory : uint32_t {
  Bus = 1u << 0,       // transactions as slices on their master's track
  Memory = 1u << 1,    // memory controller activity and bandwidth counters
  Camera = 1u << 2,    // frame (and later line) activity of the camera
  Frames = 1u << 3,    // per-frame pipeline slices (start to done)
  Firmware = 1u << 4,  // firmware phases from trace markers, on the CPU track
  Ip = 1u << 5,        // vision IPs: a slice per frame they process
  Irq = 1u << 6,       // interrupts: an instant per input raised at the GIC
};

struct TraceCategoryName {
  TraceCategory category;
  const char* name;
  const char* doc;
};

const std::vector<TraceCategoryName>& trace_category_names();

// Names accepted in a scenario: every category plus "all".
std::vector<std::string> trace_category_choices();

// Mask for a validated list of names ("all" sets every bit).
uint32_t trace_category_mask(const std::vector<std::string>& names);

}  // namespace vp
