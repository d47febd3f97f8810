// The base of every memory-mapped device: a target socket decoded by the
// device's register bank (register_bank.h: one access rule, side-effect free
// debug access), an interrupt output, and the platform's shared services.
// Statistics and trace tracks are named after the instance, so two instances
// of one device never collide. A device adds only its side effects.
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <functional>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "register_bank.h"
#include "vp/kernel/frame_table.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/kernel/waves.h"

namespace vp {

// What every component of a platform shares.
struct Services {
  StatsRegistry& stats;
  Tracer& tracer;
  FrameTable& frames;
  Waves* waves = nullptr;  // run.vcd's signals; nullptr: none
};

// An interrupt output: a rising edge per interrupt into whatever it is
// connected to (a GIC input); unconnected, interrupts go nowhere.
class InterruptLine {
 public:
  void connect(std::function<void()> input) { input_ = std::move(input); }
  void raise() const {
    if (input_) input_();
  }
  bool connected() const { return static_cast<bool>(input_); }

 private:
  std::function<void()> input_;
};

class Device : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<Device> socket;  // the register window
  InterruptLine irq;                               // its (first) interrupt output

  RegisterBank& registers() { return regs_; }
  const RegisterBank& registers() const { return regs_; }
  // Its interrupt outputs in order (irq first), as the memory map numbers them.
  const std::vector<InterruptLine*>& interrupt_outputs() const { return interrupts_; }

 protected:
  template <size_t N>
  Device(sc_core::sc_module_name name, const Services& services, const RegisterInfo (&table)[N])
      : Device(name, services, table, N) {}
  Device(sc_core::sc_module_name name, const Services& services, const RegisterInfo* table,
         size_t entries);

  // "<instance>.<leaf>": where the device's figures go in metrics.json.
  std::string stat(const std::string& leaf) const { return std::string(basename()) + "." + leaf; }
  // A track of the device's own process in trace.json.
  TraceTrack track(const std::string& thread) { return tracer_.track(basename(), thread); }
  // "<instance>.<leaf>" in waves.vcd, or nullptr when run.vcd does not select it.
  WaveSignal* wave(const std::string& leaf, unsigned width = 1, uint64_t initial = 0) {
    return waves_ ? waves_->signal(std::string(basename()) + "." + leaf, width, initial) : nullptr;
  }

  // A further interrupt output (after irq), in the memory map's order.
  void add_interrupt_output(InterruptLine& line) { interrupts_.push_back(&line); }

  RegisterBank regs_;
  StatsRegistry& stats_;
  Tracer& tracer_;
  FrameTable& frames_;
  Waves* waves_;

 private:
  std::vector<InterruptLine*> interrupts_{&irq};
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned transport_dbg(tlm::tlm_generic_payload& gp);
};

}  // namespace vp
