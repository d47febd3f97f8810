// UART: the console subset of the Zynq's Cadence UART (regs.h). Every byte the
// firmware writes to the FIFO goes to console.log (and, with --console, to
// stdout); the transmitter is never full (the model sends instantly).
#pragma once

#include <string>

#include "vp/bus/device.h"

namespace vp {

class Uart : public Device {
 public:
  Uart(sc_core::sc_module_name name, const Services& services, bool echo_to_stdout);
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  bool echo_;
  Counter& bytes_;
};

}  // namespace vp
