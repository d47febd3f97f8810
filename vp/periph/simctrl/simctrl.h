// Simulation control (regs.h): a write to EXIT ends the run with the written
// value as the firmware's exit code.
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <functional>
#include <systemc>
#include <tlm>

namespace vp {

class SimControl : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<SimControl> socket;
  std::function<void(int exit_code)> on_exit;
  explicit SimControl(sc_core::sc_module_name name);

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
};

}  // namespace vp
