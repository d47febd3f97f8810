#include "platform.h"

#include <stdexcept>

namespace vp {

Platform::Platform(sc_core::sc_module_name name, const Scenario& s, StatsRegistry& stats,
                   Tracer& tracer, FrameTable& frames)
    : sc_module(name),
      router("bus"),
      ddr("ddr", s.platform.ddr, stats, "ddr", tracer, s.run.trace.counter_window),
      camera("camera", s.camera, frames, stats, tracer) {
  const DdrConfig& d = s.platform.ddr;
  router.initiator_socket.bind(ddr.socket);
  router.map(0, d.base, d.size.bytes, "ddr");

  for (size_t i = 0; i < d.preload.size(); ++i) {
    const MemoryPreload& p = d.preload[i];
    try {
      ddr.storage().load_file(p.file, p.address - d.base);
    } catch (const std::exception& e) {
      throw std::runtime_error(
          s.source.where("platform.ddr.preload." + std::to_string(i) + ".file") +
          ": platform.ddr.preload." + std::to_string(i) + ".file: " + e.what());
    }
  }

  for (const TrafficConfig& t : s.traffic) {
    traffic.push_back(
        std::make_unique<TrafficGenerator>(t.name.c_str(), t, s.run.seed, stats, tracer));
    traffic.back()->socket.bind(router.target_socket);
  }
}

void Platform::finish(const sc_core::sc_time& end) {
  ddr.finish_trace(end);
}

}  // namespace vp
