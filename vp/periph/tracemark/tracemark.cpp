#include "tracemark.h"

#include <algorithm>
#include <cstring>

#include "regs.h"

namespace vp {

TraceMarker::TraceMarker(sc_core::sc_module_name name, Tracer& tracer, TraceTrack track,
                         StatsRegistry& stats)
    : sc_module(name),
      socket("socket"),
      tracer_(tracer),
      track_(track),
      markers_(stats.counter("cpu.markers")) {
  socket.register_b_transport(this, &TraceMarker::b_transport);
}

void TraceMarker::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  if (gp.get_data_length() != 4 || gp.get_address() % 4 != 0) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);  // 32-bit registers only
    return;
  }
  if (!gp.is_write()) {
    if (gp.get_address() != TRACEMARK_OPEN) {
      gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);  // the others are write-only
      return;
    }
    const auto open = static_cast<uint32_t>(open_.size());
    std::memcpy(gp.get_data_ptr(), &open, 4);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return;
  }
  if (gp.get_address() > TRACEMARK_INSTANT) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  uint32_t value = 0;
  std::memcpy(&value, gp.get_data_ptr(), 4);
  const sc_core::sc_time now = sc_core::sc_time_stamp() + delay;  // the CPU's local time
  switch (gp.get_address()) {
    case TRACEMARK_NAME:
      if (pending_.size() < 256) pending_ += static_cast<char>(value & 0xFF);
      break;
    case TRACEMARK_BEGIN:
      open_[value] = Open{pending_, now};
      pending_.clear();
      break;
    case TRACEMARK_END: {
      auto it = open_.find(value);
      if (it != open_.end()) {
        tracer_.complete(TraceCategory::Firmware, track_, it->second.name, it->second.start, now,
                         {{"id", static_cast<uint64_t>(value)}});
        open_.erase(it);
        markers_.add();
      }
      break;
    }
    case TRACEMARK_INSTANT:
      tracer_.instant(TraceCategory::Firmware, track_, pending_, now,
                      {{"id", static_cast<uint64_t>(value)}});
      pending_.clear();
      markers_.add();
      break;
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

void TraceMarker::finish(const sc_core::sc_time& end) {
  for (const auto& [id, open] : open_) {
    // The CPU runs ahead of SystemC time by up to a quantum: a slice it opened
    // after the run stopped ends where it began.
    tracer_.complete(TraceCategory::Firmware, track_, open.name, open.start,
                     std::max(open.start, end),
                     {{"id", static_cast<uint64_t>(id)}, {"unclosed", 1}});
  }
  open_.clear();
}

}  // namespace vp
