#include "device.h"

namespace vp {

Device::Device(sc_core::sc_module_name name, const Services& services, const RegisterInfo* table,
               size_t entries)
    : sc_module(name),
      socket("socket"),
      regs_(this->name(), table, entries),
      stats_(services.stats),
      tracer_(services.tracer),
      frames_(services.frames),
      waves_(services.waves) {
  socket.register_b_transport(this, &Device::b_transport);
  socket.register_transport_dbg(this, &Device::transport_dbg);
}

void Device::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  // The initiator's local time: the CPU runs ahead of SystemC time within its quantum.
  regs_.transport(gp, sc_core::sc_time_stamp() + delay);
}

unsigned Device::transport_dbg(tlm::tlm_generic_payload& gp) {
  return regs_.transport_dbg(gp);
}

}  // namespace vp
