// A clock domain: cycle counts <-> simulated time. Edge n of a clock lies at
// round(n * 10^12 / f) ps from the domain's origin, computed from n directly,
// so long runs accumulate no rounding drift and every timestamp can be
// derived by hand from the frequency.
#pragma once

#include <string>
#include <systemc>

#include "vp/config/units.h"

namespace vp {

class ClockDomain {
 public:
  ClockDomain(std::string name, Frequency frequency,
              sc_core::sc_time origin = sc_core::SC_ZERO_TIME);

  const std::string& name() const { return name_; }
  uint64_t hz() const { return hz_; }

  // Time of rising edge `n` (edge 0 is the origin).
  sc_core::sc_time edge(uint64_t n) const;
  // Index of the first edge at or after `t`.
  uint64_t edge_at_or_after(const sc_core::sc_time& t) const;
  // Index of the last edge at or before `t` (0 if t precedes the origin).
  uint64_t edge_at_or_before(const sc_core::sc_time& t) const;
  // The first edge at or after `t`.
  sc_core::sc_time next_edge(const sc_core::sc_time& t) const { return edge(edge_at_or_after(t)); }
  // Duration of `n` cycles measured from the origin (edge(n) - origin).
  sc_core::sc_time cycles(uint64_t n) const;

 private:
  uint64_t edge_ps(uint64_t n) const;  // relative to the origin
  std::string name_;
  uint64_t hz_;
  uint64_t origin_ps_;
  // 10^12 = period_whole_ * hz_ + period_rem_: edge_ps() in 64-bit
  // arithmetic.
  uint64_t period_whole_;
  uint64_t period_rem_;
  double cycles_per_ps_;  // edge_at_or_after()'s first guess, corrected exactly
};

// sc_time from whole picoseconds. The platform runs at SystemC's default
// 1 ps resolution, which run setup checks, so this is exact.
inline sc_core::sc_time ps_time(uint64_t ps) {
  return sc_core::sc_time::from_value(ps);
}
inline sc_core::sc_time to_sc_time(Duration d) {
  return ps_time(d.ps);
}
inline uint64_t to_ps(const sc_core::sc_time& t) {
  return t.value();
}

}  // namespace vp
