// The Cortex-A9 global timer (regs.h): a 64-bit up-counter at PERIPHCLK /
// (prescaler + 1), a comparator that sets the event flag (and interrupts,
// through the GIC, when enabled) when the counter reaches it, and optional
// auto-increment of the comparator for periodic interrupts. The counter is
// computed from simulated time on each read (at the reader's local time), and
// the comparator match is an exactly timed event.
#pragma once

#include "vp/bus/device.h"
#include "vp/kernel/clock.h"

namespace vp {

class GlobalTimer : public Device {
 public:
  GlobalTimer(sc_core::sc_module_name name, const Services& services, Frequency periphclk);

 private:
  uint64_t counter_at(const sc_core::sc_time& t, uint32_t control) const;
  uint64_t counter_at(const sc_core::sc_time& t) const;
  uint64_t compare() const;
  void restart_counting(const sc_core::sc_time& t, uint64_t value);
  void schedule_match(const sc_core::sc_time& now);
  void on_match();

  ClockDomain clock_;
  uint64_t base_value_ = 0;  // counter value at base_edge_
  uint64_t base_edge_ = 0;   // PERIPHCLK edge when counting (re)started
  sc_core::sc_event match_;
};

}  // namespace vp
