#include "clock.h"

namespace vp {

namespace {
__extension__ typedef unsigned __int128 u128;
constexpr uint64_t kPsPerSecond = 1000000000000ull;
}  // namespace

ClockDomain::ClockDomain(std::string name, Frequency frequency, sc_core::sc_time origin)
    : name_(std::move(name)), hz_(frequency.hz), origin_ps_(to_ps(origin)) {
  if (hz_ == 0)
    SC_REPORT_FATAL("slamvp/clock", ("clock domain '" + name_ + "' has frequency 0").c_str());
  period_whole_ = kPsPerSecond / hz_;
  period_rem_ = kPsPerSecond % hz_;
  cycles_per_ps_ = static_cast<double>(hz_) / static_cast<double>(kPsPerSecond);
}

uint64_t ClockDomain::edge_ps(uint64_t n) const {
  // round(n * 1e12 / hz) in integers, in 64 bits where it can be (a 128-bit
  // division is a library call, and this runs several times per bus
  // transaction). With 1e12 = whole * hz + rem, n * 1e12 is n * whole * hz
  // plus n * rem: the quotient is n * whole plus the rounded quotient of
  // n * rem, while n * rem fits (the switch clock's first 290 s).
  uint64_t part;
  if (!__builtin_mul_overflow(n, period_rem_, &part) && part <= UINT64_MAX - hz_ / 2)
    return n * period_whole_ + (part + hz_ / 2) / hz_;
  // Later, with n = q * hz + r: q * 1e12 + r * whole + round(r * rem / hz),
  // where r * rem + hz / 2 < hz^2 fits for any clock up to 4.29 GHz.
  if (hz_ <= UINT32_MAX) {
    const uint64_t q = n / hz_, r = n % hz_;
    return q * kPsPerSecond + r * period_whole_ + (r * period_rem_ + hz_ / 2) / hz_;
  }
  const u128 num = static_cast<u128>(n) * kPsPerSecond;
  return static_cast<uint64_t>((num + hz_ / 2) / hz_);
}

sc_core::sc_time ClockDomain::edge(uint64_t n) const {
  return ps_time(origin_ps_ + edge_ps(n));
}

sc_core::sc_time ClockDomain::cycles(uint64_t n) const {
  return ps_time(edge_ps(n));
}

uint64_t ClockDomain::edge_at_or_after(const sc_core::sc_time& t) const {
  const uint64_t ps = to_ps(t);
  if (ps <= origin_ps_) return 0;
  const uint64_t rel = ps - origin_ps_;
  // Estimate (within a cycle or two), then correct exactly. Edge n is at or
  // after rel when edge_ps(n) = floor((n 10^12 + floor(hz / 2)) / hz) >= rel,
  // that is n 10^12 + floor(hz / 2) >= rel hz: two products, no division.
  const u128 target = static_cast<u128>(rel) * hz_;
  const uint64_t half = hz_ / 2;
  auto reached = [&](uint64_t e) { return static_cast<u128>(e) * kPsPerSecond + half >= target; };
  uint64_t n = static_cast<uint64_t>(static_cast<double>(rel) * cycles_per_ps_);
  while (n > 0 && reached(n - 1)) --n;
  while (!reached(n)) ++n;
  return n;
}

uint64_t ClockDomain::edge_at_or_before(const sc_core::sc_time& t) const {
  const uint64_t ps = to_ps(t);
  if (ps <= origin_ps_) return 0;
  uint64_t n = edge_at_or_after(t);
  if (edge_ps(n) > ps - origin_ps_) --n;
  return n;
}

}  // namespace vp
