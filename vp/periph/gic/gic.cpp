#include "gic.h"

#include <algorithm>

#include "regs.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {GIC_REGISTERS(SLAMVP_REGISTER)};
}

GicLite::GicLite(sc_core::sc_module_name name, const Services& services)
    : Device(name, services, kRegisters),
      cpu_irq("cpu_irq"),
      enable_(regs_.at(GIC_ENABLE_SET)),
      pending_(regs_.at(GIC_PENDING)),
      active_(regs_.at(GIC_ACTIVE)),
      track_(track("interrupts")) {
  for (unsigned i = 0; i < GIC_INPUTS; ++i) {
    pending_waves_.push_back(wave("irq" + std::to_string(i) + ".pending"));
    active_waves_.push_back(wave("irq" + std::to_string(i) + ".active"));
  }
  irq_wave_ = wave("cpu_irq");
  SC_HAS_PROCESS(GicLite);
  SC_METHOD(drive_irq);
  sensitive << irq_level_changed_;
  regs_.on_write(GIC_CTRL, [this](const RegisterEvent& e) { update(e.time); });
  regs_.on_write(GIC_ENABLE_SET, [this](const RegisterEvent& e) {
    enable_ = e.old | e.data;
    update(e.time);
  });
  regs_.on_write(GIC_ENABLE_CLR, [this](const RegisterEvent& e) {
    enable_ &= ~e.data;
    update(e.time);
  });
  regs_.on_write(GIC_SET_PENDING, [this](const RegisterEvent& e) {
    pending_ |= e.data;
    update(e.time);
  });
  regs_.on_write(GIC_EOI, [this](const RegisterEvent& e) {
    if (e.data < GIC_INPUTS) active_ &= ~(1u << e.data);
    update(e.time);
  });
  regs_.on_write(GIC_PRIORITY(0), [this](const RegisterEvent& e) { update(e.time); });
  regs_.compute(GIC_ACK, [this](const RegisterEvent&) {
    const int id = most_urgent_deliverable();
    return id < 0 ? GIC_SPURIOUS : static_cast<uint32_t>(id);
  });
  regs_.on_read(GIC_ACK, [this](const RegisterEvent& e) {
    if (e.value == GIC_SPURIOUS) return;
    pending_ &= ~(1u << e.value);
    active_ |= 1u << e.value;
    update(e.time);
  });
}

void GicLite::raise(unsigned input) {
  if (input >= GIC_INPUTS) return;
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  if (tracer_.on(TraceCategory::Irq))
    tracer_.instant(TraceCategory::Irq, track_, "irq " + std::to_string(input), now,
                    {{"input", static_cast<uint64_t>(input)}});
  pending_ |= 1u << input;
  update(now);
}

int GicLite::most_urgent_deliverable() const {
  const auto priority = [this](unsigned i) { return regs_.get(GIC_PRIORITY(i)); };
  // The running priority: the most urgent active input (256 = none active).
  uint32_t running = 256;
  for (unsigned i = 0; i < GIC_INPUTS; ++i)
    if (active_ & (1u << i)) running = std::min(running, priority(i));
  int best = -1;
  for (unsigned i = 0; i < GIC_INPUTS; ++i) {
    const uint32_t bit = 1u << i;
    if (!(pending_ & enable_ & bit) || (active_ & bit)) continue;
    if (priority(i) >= running) continue;  // must preempt what runs
    if (best < 0 || priority(i) < priority(static_cast<unsigned>(best))) best = static_cast<int>(i);
  }
  return best;
}

void GicLite::update(const sc_core::sc_time& at) {
  if (const uint32_t changed = (pending_ ^ waved_pending_) | (active_ ^ waved_active_)) {
    for (unsigned i = 0; i < GIC_INPUTS; ++i) {
      const uint32_t bit = 1u << i;
      if (!(changed & bit)) continue;
      if (pending_waves_[i]) pending_waves_[i]->set(at, (pending_ & bit) != 0);
      if (active_waves_[i]) active_waves_[i]->set(at, (active_ & bit) != 0);
    }
    waved_pending_ = pending_;
    waved_active_ = active_;
  }
  wave_at_ = at;
  irq_level_ = (regs_.get(GIC_CTRL) & 1u) && most_urgent_deliverable() >= 0;
  // Immediate: drive_irq runs in this evaluation phase, so the line changes
  // in the next delta exactly as a direct write from the caller would.
  irq_level_changed_.notify();
}

void GicLite::drive_irq() {
  cpu_irq.write(irq_level_);
  // In the wave at the time of the change that moved it (a register access
  // at the CPU's local time), not the delta the signal follows in.
  if (irq_wave_) irq_wave_->set(std::max(wave_at_, sc_core::sc_time_stamp()), irq_level_);
}

}  // namespace vp
