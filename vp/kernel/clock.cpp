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
}

uint64_t ClockDomain::edge_ps(uint64_t n) const {
  // round(n * 1e12 / hz) without overflow or floating point.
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
  // Estimate, then correct for the rounding in edge_ps().
  uint64_t n = static_cast<uint64_t>((static_cast<u128>(rel) * hz_) / kPsPerSecond);
  while (n > 0 && edge_ps(n - 1) >= rel) --n;
  while (edge_ps(n) < rel) ++n;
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
