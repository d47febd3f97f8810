#include <gtest/gtest.h>

#include "vp/kernel/clock.h"

using vp::ClockDomain;
using vp::Frequency;
using vp::ps_time;

TEST(ClockDomain, EdgesAreRoundedFromTheEdgeIndexWithoutDrift) {
  const ClockDomain hp("hp", Frequency{150'000'000});  // 6666.67 ps period
  EXPECT_EQ(hp.edge(0), ps_time(0));
  EXPECT_EQ(hp.edge(1), ps_time(6667));
  EXPECT_EQ(hp.edge(2), ps_time(13333));
  EXPECT_EQ(hp.edge(3), ps_time(20000));
  // 150e6 edges are exactly one second: no accumulated rounding.
  EXPECT_EQ(hp.edge(150'000'000), ps_time(1'000'000'000'000ull));
}

TEST(ClockDomain, FindsTheEdgeAtOrAroundATime) {
  const ClockDomain hp("hp", Frequency{150'000'000});
  EXPECT_EQ(hp.edge_at_or_after(ps_time(0)), 0u);
  EXPECT_EQ(hp.edge_at_or_after(ps_time(1)), 1u);
  EXPECT_EQ(hp.edge_at_or_after(ps_time(6667)), 1u);
  EXPECT_EQ(hp.edge_at_or_after(ps_time(6668)), 2u);
  EXPECT_EQ(hp.edge_at_or_before(ps_time(6666)), 0u);
  EXPECT_EQ(hp.edge_at_or_before(ps_time(6667)), 1u);
  EXPECT_EQ(hp.next_edge(ps_time(13334)), ps_time(20000));
}

TEST(ClockDomain, OriginShiftsEveryEdge) {
  const ClockDomain pclk("pclk", Frequency{25'175'000}, ps_time(1000));
  // Edge 1 at 1000 + round(1e12 / 25.175e6) = 1000 + 39722 ps.
  EXPECT_EQ(pclk.edge(1), ps_time(40722));
  EXPECT_EQ(pclk.edge_at_or_after(ps_time(500)), 0u);
  EXPECT_EQ(pclk.cycles(1), ps_time(39722));
}

namespace {
__extension__ typedef unsigned __int128 u128;
// The definition, round(n * 10^12 / f), in 128-bit arithmetic.
u128 edge_by_definition(uint64_t n, uint64_t hz) {
  return (static_cast<u128>(n) * 1'000'000'000'000ull + hz / 2) / hz;
}
}  // namespace

TEST(ClockDomain, EveryEdgeIsTheDefinitionsFromTheFirstCycleToDaysOfSimulatedTime) {
  // Odd frequencies (the switch's 3200/9 MHz, the DDR's 533.3 MHz, the
  // camera's 25.175 MHz, 1 Hz, a prime near 1 GHz, 5 GHz) and edge indices
  // where n * (10^12 mod f) no longer fits 64 bits (the arithmetic changes
  // there, and again above 2^32 Hz).
  const uint64_t frequencies[] = {355'555'555, 533'333'333, 25'175'000,  1,
                                  999'999'937, 666'666'667, 150'000'000, 5'000'000'003};
  for (const uint64_t hz : frequencies) {
    const ClockDomain clock("c", Frequency{hz});
    const uint64_t rem = 1'000'000'000'000ull % hz;
    const uint64_t limit = rem ? UINT64_MAX / rem : 0;  // the last n of 64-bit arithmetic
    std::vector<uint64_t> ns;
    for (uint64_t n = 0; n < 5000; ++n) ns.push_back(n);
    for (uint64_t n = 1; n < 1'000'000'000'000ull; n = n * 3 + 7) ns.push_back(n);
    if (limit) {
      for (uint64_t d = 0; d < 4; ++d) {
        ns.push_back(limit - d);
        if (limit < UINT64_MAX / 2) ns.push_back(limit + 1 + d);
      }
    }
    for (const uint64_t n : ns) {
      if (edge_by_definition(n, hz) > UINT64_MAX / 2) continue;  // beyond sc_time
      const auto ps = static_cast<uint64_t>(edge_by_definition(n, hz));
      ASSERT_EQ(clock.edge(n).value(), ps) << hz << " Hz, edge " << n;
      // The edge found for a time is the first at or after it.
      ASSERT_EQ(clock.edge_at_or_after(ps_time(ps)), n) << hz << " Hz, edge " << n;
      if (n > 0 && edge_by_definition(n - 1, hz) + 1 < ps) {
        ASSERT_EQ(clock.edge_at_or_after(ps_time(ps - 1)), n) << hz << " Hz, edge " << n;
        ASSERT_EQ(clock.edge_at_or_before(ps_time(ps - 1)), n - 1) << hz << " Hz, edge " << n;
      }
    }
  }
}
