// GIC-lite (regs.h): interrupt inputs from peripherals, one IRQ line to the CPU.
#pragma once

#include "vp/bus/device.h"

namespace vp {

class GicLite : public Device {
 public:
  // To the CPU: level, asserted while an interrupt is deliverable. Driven by
  // the GIC's own method only: register accesses (the CPU's thread) and
  // raises (any peripheral's process) change the state and wake it, so two
  // processes raising in one delta never both write the signal.
  sc_core::sc_signal<bool> cpu_irq;

  GicLite(sc_core::sc_module_name name, const Services& services);
  // A peripheral's interrupt input goes pending (edge) on `input`.
  void raise(unsigned input);

 private:
  int most_urgent_deliverable() const;
  void update();
  void drive_irq();

  bool irq_level_ = false;
  sc_core::sc_event irq_level_changed_;

  uint32_t& enable_;
  uint32_t& pending_;
  uint32_t& active_;
};

}  // namespace vp
