#include "simctrl.h"

#include <cstring>

#include "regs.h"

namespace vp {

SimControl::SimControl(sc_core::sc_module_name name) : sc_module(name), socket("socket") {
  socket.register_b_transport(this, &SimControl::b_transport);
}

void SimControl::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
  const uint64_t offset = gp.get_address();
  const bool exit_reg = offset == SIMCTRL_EXIT, id_reg = offset == SIMCTRL_ID && !gp.is_write();
  if (gp.get_data_length() != 4 || !(exit_reg || id_reg)) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (gp.is_write()) {
    int32_t code = 0;
    std::memcpy(&code, gp.get_data_ptr(), 4);
    if (on_exit) on_exit(code);
  } else {
    const uint32_t value = id_reg ? SIMCTRL_ID_VALUE : 0;
    std::memcpy(gp.get_data_ptr(), &value, 4);
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace vp
