// GIC-lite (regs.h): interrupt inputs from peripherals, one IRQ line to the CPU.
#pragma once

#include "vp/bus/device.h"

namespace vp {

class GicLite : public Device {
 public:
  // To the CPU: level, asserted while an interrupt is deliverable. Written from
  // the CPU thread (register accesses) and from peripherals: many writers.
  sc_core::sc_signal<bool, sc_core::SC_MANY_WRITERS> cpu_irq;

  GicLite(sc_core::sc_module_name name, const Services& services);
  // A peripheral's interrupt input goes pending (edge) on `input`.
  void raise(unsigned input);

 private:
  int most_urgent_deliverable() const;
  void update();

  uint32_t& enable_;
  uint32_t& pending_;
  uint32_t& active_;
};

}  // namespace vp
