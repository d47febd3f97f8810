// UART: the console subset of the Zynq's Cadence UART (regs.h). Every byte the
// firmware writes to the FIFO goes to console.log (and, with --console, to
// stdout); the transmitter is never full (the model sends instantly).
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <string>
#include <systemc>
#include <tlm>

#include "vp/kernel/stats.h"

namespace vp {

class Uart : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<Uart> socket;
  Uart(sc_core::sc_module_name name, StatsRegistry& stats, bool echo_to_stdout);
  const std::string& text() const { return text_; }

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  std::string text_;
  uint32_t control_ = 0, mode_ = 0;
  bool echo_;
  Counter& bytes_;
};

}  // namespace vp
