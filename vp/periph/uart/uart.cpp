#include "uart.h"

#include <cstdio>
#include <cstring>

#include "regs.h"

namespace vp {

Uart::Uart(sc_core::sc_module_name name, StatsRegistry& stats, bool echo_to_stdout)
    : sc_module(name),
      socket("socket"),
      echo_(echo_to_stdout),
      bytes_(stats.counter("uart.bytes")) {
  socket.register_b_transport(this, &Uart::b_transport);
}

void Uart::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
  if (gp.get_data_length() != 4 || gp.get_address() % 4 != 0) {
    gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);  // 32-bit registers only
    return;
  }
  uint32_t value = 0;
  std::memcpy(&value, gp.get_data_ptr(), 4);
  const uint64_t offset = gp.get_address();
  if (gp.is_write()) {
    if (offset == UART_CR)
      control_ = value;
    else if (offset == UART_MR)
      mode_ = value;
    else if (offset == UART_FIFO) {
      const char c = static_cast<char>(value & 0xFF);
      if (c != '\r') {
        text_ += c;
        if (echo_) {
          std::fputc(c, stdout);
          if (c == '\n') std::fflush(stdout);
        }
      }
      bytes_.add();
    } else {
      gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return;
    }
  } else {
    if (offset == UART_CR)
      value = control_;
    else if (offset == UART_MR)
      value = mode_;
    else if (offset == UART_SR)
      value = UART_SR_TXEMPTY;
    else if (offset == UART_FIFO)
      value = 0;
    else {
      gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return;
    }
    std::memcpy(gp.get_data_ptr(), &value, 4);
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace vp
