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
      active_(regs_.at(GIC_ACTIVE)) {
  SC_HAS_PROCESS(GicLite);
  SC_METHOD(drive_irq);
  sensitive << irq_level_changed_;
  regs_.on_write(GIC_CTRL, [this](const RegisterEvent&) { update(); });
  regs_.on_write(GIC_ENABLE_SET, [this](const RegisterEvent& e) {
    enable_ = e.old | e.data;
    update();
  });
  regs_.on_write(GIC_ENABLE_CLR, [this](const RegisterEvent& e) {
    enable_ &= ~e.data;
    update();
  });
  regs_.on_write(GIC_SET_PENDING, [this](const RegisterEvent& e) {
    pending_ |= e.data;
    update();
  });
  regs_.on_write(GIC_EOI, [this](const RegisterEvent& e) {
    if (e.data < GIC_INPUTS) active_ &= ~(1u << e.data);
    update();
  });
  regs_.on_write(GIC_PRIORITY(0), [this](const RegisterEvent&) { update(); });
  regs_.compute(GIC_ACK, [this](const RegisterEvent&) {
    const int id = most_urgent_deliverable();
    return id < 0 ? GIC_SPURIOUS : static_cast<uint32_t>(id);
  });
  regs_.on_read(GIC_ACK, [this](const RegisterEvent& e) {
    if (e.value == GIC_SPURIOUS) return;
    pending_ &= ~(1u << e.value);
    active_ |= 1u << e.value;
    update();
  });
}

void GicLite::raise(unsigned input) {
  if (input >= GIC_INPUTS) return;
  pending_ |= 1u << input;
  update();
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

void GicLite::update() {
  irq_level_ = (regs_.get(GIC_CTRL) & 1u) && most_urgent_deliverable() >= 0;
  // Immediate: drive_irq runs in this evaluation phase, so the line changes
  // in the next delta exactly as a direct write from the caller would.
  irq_level_changed_.notify();
}

void GicLite::drive_irq() {
  cpu_irq.write(irq_level_);
}

}  // namespace vp
