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
  // After a change of state at `at` (a peripheral's raise: now; a register
  // access: the CPU's local time).
  void update(const sc_core::sc_time& at);
  void drive_irq();

  bool irq_level_ = false;
  sc_core::sc_event irq_level_changed_;

  uint32_t& enable_;
  uint32_t& pending_;
  uint32_t& active_;

  TraceTrack track_;
  // waves.vcd: each input's pending and active bit, and the CPU's IRQ line.
  std::vector<WaveSignal*> pending_waves_, active_waves_;
  WaveSignal* irq_wave_ = nullptr;
  uint32_t waved_pending_ = 0, waved_active_ = 0;
  sc_core::sc_time wave_at_;
};

}  // namespace vp
