// Simulation control (regs.h): a write to EXIT ends the run with the written
// value as the firmware's exit code; MAPPING tells the firmware where each
// vision stage runs; the REPORT registers hand a result list to the platform.
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <functional>
#include <string>
#include <systemc>
#include <tlm>

namespace vp {

class SimControl : public sc_core::sc_module {
 public:
  struct Report {
    uint32_t kind, frame, address, count;
    sc_core::sc_time at;  // the firmware's time of the commit
  };
  tlm_utils::simple_target_socket<SimControl> socket;
  std::function<void(int exit_code)> on_exit;
  // Takes a committed report; returns why it cannot (empty: taken).
  std::function<std::string(const Report&)> on_report;

  SimControl(sc_core::sc_module_name name, uint32_t mapping);

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  uint32_t mapping_;
  uint32_t frame_ = 0, address_ = 0, count_ = 0;
};

}  // namespace vp
