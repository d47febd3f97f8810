// The platform as the scenario describes it: today the DDR behind an address
// decoder, the camera and the traffic generators. Each later issue adds its
// blocks here (interconnect, CPU, DMA, vision IPs) from its scenario section.
#pragma once

#include <memory>
#include <systemc>
#include <vector>

#include "frame_table.h"
#include "vp/bus/router.h"
#include "vp/camera/camera.h"
#include "vp/config/scenario.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/mem/fixed_latency_memory.h"
#include "vp/traffic/traffic_generator.h"

namespace vp {

class Platform : public sc_core::sc_module {
 public:
  Platform(sc_core::sc_module_name name, const Scenario& scenario, StatsRegistry& stats,
           Tracer& tracer, FrameTable& frames);

  // End-of-run bookkeeping (counter tracks) at simulated time `end`.
  void finish(const sc_core::sc_time& end);

  Router router;
  FixedLatencyMemory ddr;
  Camera camera;
  std::vector<std::unique_ptr<TrafficGenerator>> traffic;
};

}  // namespace vp
