#include "global_timer.h"

#include <functional>

#include "regs.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {GTIMER_REGISTERS(SLAMVP_REGISTER)};
constexpr uint64_t kLow = 0xFFFFFFFFull;
}  // namespace

GlobalTimer::GlobalTimer(sc_core::sc_module_name name, const Services& services,
                         Frequency periphclk)
    : Device(name, services, kRegisters), clock_(std::string(this->name()) + ".clock", periphclk) {
  regs_.compute(GTIMER_COUNTER_LO, [this](const RegisterEvent& e) {
    return static_cast<uint32_t>(counter_at(e.time));
  });
  regs_.compute(GTIMER_COUNTER_HI, [this](const RegisterEvent& e) {
    return static_cast<uint32_t>(counter_at(e.time) >> 32);
  });
  // Every write may move the next match; the counter and control writes restart counting first.
  const auto then_reschedule = [this](std::function<void(const RegisterEvent&)> effect) {
    return [this, effect](const RegisterEvent& e) {
      if (effect) effect(e);
      schedule_match(e.time);
    };
  };
  regs_.on_write(GTIMER_COUNTER_LO, then_reschedule([this](const RegisterEvent& e) {
                   restart_counting(e.time, (counter_at(e.time) & ~kLow) | e.data);
                 }));
  regs_.on_write(GTIMER_COUNTER_HI, then_reschedule([this](const RegisterEvent& e) {
                   restart_counting(e.time, (counter_at(e.time) & kLow) | (uint64_t{e.data} << 32));
                 }));
  // Enable and prescaler changes take effect from now: the count so far is
  // what the old control made of it.
  regs_.on_write(GTIMER_CONTROL, then_reschedule([this](const RegisterEvent& e) {
                   restart_counting(e.time, counter_at(e.time, e.old));
                 }));
  for (const uint32_t r : {GTIMER_STATUS, GTIMER_COMPARE_LO, GTIMER_COMPARE_HI, GTIMER_AUTO_INC})
    regs_.on_write(r, then_reschedule(nullptr));
  SC_HAS_PROCESS(GlobalTimer);
  SC_METHOD(on_match);
  sensitive << match_;
  dont_initialize();
}

uint64_t GlobalTimer::compare() const {
  return (uint64_t{regs_.get(GTIMER_COMPARE_HI)} << 32) | regs_.get(GTIMER_COMPARE_LO);
}

uint64_t GlobalTimer::counter_at(const sc_core::sc_time& t, uint32_t control) const {
  if (!(control & GTIMER_CONTROL_ENABLE)) return base_value_;
  const uint64_t prescale = ((control >> 8) & 0xFF) + 1;
  const uint64_t edges = clock_.edge_at_or_before(t);
  return base_value_ + (edges > base_edge_ ? (edges - base_edge_) / prescale : 0);
}

uint64_t GlobalTimer::counter_at(const sc_core::sc_time& t) const {
  return counter_at(t, regs_.get(GTIMER_CONTROL));
}

void GlobalTimer::restart_counting(const sc_core::sc_time& t, uint64_t value) {
  base_value_ = value;
  base_edge_ = clock_.edge_at_or_before(t);
}

void GlobalTimer::schedule_match(const sc_core::sc_time& now) {
  match_.cancel();
  const uint32_t control = regs_.get(GTIMER_CONTROL);
  const uint32_t need = GTIMER_CONTROL_ENABLE | GTIMER_CONTROL_COMP_ENABLE;
  if ((control & need) != need) return;
  const uint64_t value = counter_at(now);
  const uint64_t prescale = ((control >> 8) & 0xFF) + 1;
  const uint64_t ticks = compare() > value ? compare() - value : 0;
  // The edge at which the counter reaches the comparator.
  const uint64_t edge = base_edge_ + (value - base_value_ + ticks) * prescale;
  const sc_core::sc_time at = clock_.edge(edge);
  match_.notify(at > sc_core::sc_time_stamp() ? at - sc_core::sc_time_stamp()
                                              : sc_core::SC_ZERO_TIME);
}

void GlobalTimer::on_match() {
  regs_.at(GTIMER_STATUS) |= 1u;
  const uint32_t control = regs_.get(GTIMER_CONTROL);
  if (control & GTIMER_CONTROL_IRQ_ENABLE) irq.raise();
  if (control & GTIMER_CONTROL_AUTO_INC) {
    const uint64_t next = compare() + regs_.get(GTIMER_AUTO_INC);
    regs_.set(GTIMER_COMPARE_LO, static_cast<uint32_t>(next));
    regs_.set(GTIMER_COMPARE_HI, static_cast<uint32_t>(next >> 32));
    schedule_match(sc_core::sc_time_stamp());
  }
}

}  // namespace vp
