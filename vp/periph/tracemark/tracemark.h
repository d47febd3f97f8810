// Trace marker (regs.h): turns the firmware's begin/end/instant markers into
// slices and instants on the CPU's track of trace.json (category `fw`), at
// the CPU's local time of the register write. A slice still open at the end
// of the run is closed there.
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <map>
#include <string>
#include <systemc>
#include <tlm>

#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"

namespace vp {

class TraceMarker : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<TraceMarker> socket;
  TraceMarker(sc_core::sc_module_name name, Tracer& tracer, TraceTrack track, StatsRegistry& stats);
  void finish(const sc_core::sc_time& end);

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  struct Open {
    std::string name;
    sc_core::sc_time start;
  };
  Tracer& tracer_;
  TraceTrack track_;
  std::string pending_;
  std::map<uint32_t, Open> open_;
  Counter& markers_;
};

}  // namespace vp
