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
