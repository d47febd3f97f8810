// Trace marker (regs.h): turns the firmware's begin/end/instant markers into
// slices and instants on the CPU's track of trace.json (category `fw`), at
// the CPU's local time of the register write. A slice still open at the end
// of the run is closed there. The marks belong to the CPU that writes them:
// its track (CPU, "firmware") and its figure CPU.markers.
#pragma once

#include <map>
#include <string>

#include "vp/bus/device.h"

namespace vp {

class TraceMarker : public Device {
 public:
  TraceMarker(sc_core::sc_module_name name, const Services& services, const std::string& cpu);
  void finish(const sc_core::sc_time& end);

 private:
  struct Open {
    std::string name;
    sc_core::sc_time start;
  };
  TraceTrack track_;
  std::string pending_;
  std::map<uint32_t, Open> open_;
  Counter& markers_;
};

}  // namespace vp
