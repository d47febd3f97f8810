#include "global_timer.h"

#include <cstring>

#include "regs.h"

namespace vp {

GlobalTimer::GlobalTimer(sc_core::sc_module_name name, Frequency periphclk)
    : sc_module(name), socket("socket"), clock_(std::string(this->name()) + ".clock", periphclk) {
  socket.register_b_transport(this, &GlobalTimer::b_transport);
  SC_HAS_PROCESS(GlobalTimer);
  SC_METHOD(on_match);
  sensitive << match_;
  dont_initialize();
}

uint64_t GlobalTimer::counter_at(const sc_core::sc_time& t) const {
  if (!(control_ & GTIMER_CONTROL_ENABLE)) return base_value_;
  const uint64_t prescale = ((control_ >> 8) & 0xFF) + 1;
  const uint64_t edges = clock_.edge_at_or_before(t);
  return base_value_ + (edges > base_edge_ ? (edges - base_edge_) / prescale : 0);
}

void GlobalTimer::restart_counting(const sc_core::sc_time& t, uint64_t value) {
  base_value_ = value;
  base_edge_ = clock_.edge_at_or_before(t);
}

void GlobalTimer::schedule_match(const sc_core::sc_time& now) {
  match_.cancel();
  const uint32_t need = GTIMER_CONTROL_ENABLE | GTIMER_CONTROL_COMP_ENABLE;
  if ((control_ & need) != need) return;
  const uint64_t value = counter_at(now);
  const uint64_t prescale = ((control_ >> 8) & 0xFF) + 1;
  const uint64_t ticks = compare_ > value ? compare_ - value : 0;
  // The edge at which the counter reaches the comparator.
  const uint64_t edge = base_edge_ + (value - base_value_ + ticks) * prescale;
  const sc_core::sc_time at = clock_.edge(edge);
  match_.notify(at > sc_core::sc_time_stamp() ? at - sc_core::sc_time_stamp()
                                              : sc_core::SC_ZERO_TIME);
}

void GlobalTimer::on_match() {
  status_ |= 1u;
  if ((control_ & GTIMER_CONTROL_IRQ_ENABLE) && on_interrupt) on_interrupt();
  if (control_ & GTIMER_CONTROL_AUTO_INC) {
    compare_ += auto_increment_;
    schedule_match(sc_core::sc_time_stamp());
  }
}

void GlobalTimer::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  const uint64_t offset = gp.get_address();
  if (gp.get_data_length() != 4 || offset % 4 != 0 || offset > GTIMER_AUTO_INC) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  const sc_core::sc_time now = sc_core::sc_time_stamp() + delay;  // the initiator's local time
  uint32_t v = 0;
  std::memcpy(&v, gp.get_data_ptr(), 4);
  if (gp.is_write()) {
    switch (offset) {
      case GTIMER_COUNTER_LO:
        restart_counting(now, (counter_at(now) & ~0xFFFFFFFFull) | v);
        break;
      case GTIMER_COUNTER_HI:
        restart_counting(now, (counter_at(now) & 0xFFFFFFFFull) | (uint64_t{v} << 32));
        break;
      case GTIMER_CONTROL: {
        const uint64_t value = counter_at(now);
        control_ = v;
        restart_counting(now, value);  // enable and prescaler changes take effect from now
        break;
      }
      case GTIMER_STATUS:
        status_ &= ~(v & 1u);
        break;
      case GTIMER_COMPARE_LO:
        compare_ = (compare_ & ~0xFFFFFFFFull) | v;
        break;
      case GTIMER_COMPARE_HI:
        compare_ = (compare_ & 0xFFFFFFFFull) | (uint64_t{v} << 32);
        break;
      case GTIMER_AUTO_INC:
        auto_increment_ = v;
        break;
    }
    schedule_match(now);
  } else {
    const uint64_t value = counter_at(now);
    switch (offset) {
      case GTIMER_COUNTER_LO:
        v = static_cast<uint32_t>(value);
        break;
      case GTIMER_COUNTER_HI:
        v = static_cast<uint32_t>(value >> 32);
        break;
      case GTIMER_CONTROL:
        v = control_;
        break;
      case GTIMER_STATUS:
        v = status_;
        break;
      case GTIMER_COMPARE_LO:
        v = static_cast<uint32_t>(compare_);
        break;
      case GTIMER_COMPARE_HI:
        v = static_cast<uint32_t>(compare_ >> 32);
        break;
      case GTIMER_AUTO_INC:
        v = auto_increment_;
        break;
    }
    std::memcpy(gp.get_data_ptr(), &v, 4);
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace vp
