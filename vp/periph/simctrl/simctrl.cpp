#include "simctrl.h"

#include <cstring>

#include "regs.h"

namespace vp {

SimControl::SimControl(sc_core::sc_module_name name) : sc_module(name), socket("socket") {
  socket.register_b_transport(this, &SimControl::b_transport);
}

void SimControl::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
  if (gp.get_data_length() != 4 || gp.get_address() != SIMCTRL_EXIT) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (gp.is_write()) {
    int32_t code = 0;
    std::memcpy(&code, gp.get_data_ptr(), 4);
    if (on_exit) on_exit(code);
  } else {
    std::memset(gp.get_data_ptr(), 0, 4);
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace vp
