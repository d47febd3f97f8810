#include "uart.h"

#include <cstdio>

#include "regs.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {UART_REGISTERS(SLAMVP_REGISTER)};
}

Uart::Uart(sc_core::sc_module_name name, const Services& services, bool echo_to_stdout)
    : Device(name, services, kRegisters),
      echo_(echo_to_stdout),
      bytes_(stats_.counter(stat("bytes"))) {
  regs_.on_write(UART_FIFO, [this](const RegisterEvent& e) {
    const char c = static_cast<char>(e.data & 0xFF);
    if (c != '\r') {
      text_ += c;
      if (echo_) {
        std::fputc(c, stdout);
        if (c == '\n') std::fflush(stdout);
      }
    }
    bytes_.add();
  });
}

}  // namespace vp
