// GIC-lite (regs.h): interrupt inputs from peripherals, one IRQ line to the CPU.
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <array>
#include <systemc>
#include <tlm>

namespace vp {

class GicLite : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<GicLite> socket;
  // To the CPU: level, asserted while an interrupt is deliverable. Written from
  // the CPU thread (register accesses) and from peripherals: many writers.
  sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS> irq;

  explicit GicLite(sc_core::sc_module_name name);
  // A peripheral's interrupt input goes pending (edge) on `input`.
  void raise(unsigned input);

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  int most_urgent_deliverable() const;
  void update();

  bool enabled_ = false;
  uint32_t enable_ = 0, pending_ = 0, active_ = 0;
  std::array<uint8_t, 32> priority_{};
};

}  // namespace vp
