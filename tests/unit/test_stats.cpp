#include <gtest/gtest.h>

#include "vp/kernel/stats.h"

using vp::Histogram;
using vp::StatsRegistry;

TEST(Histogram, PercentilesAreExactNearestRank) {
  Histogram h;
  for (uint64_t v = 100; v >= 1; --v) h.add(v);  // 1..100 in reverse order
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.percentile(50), 50u);
  EXPECT_EQ(h.percentile(99), 99u);
  EXPECT_EQ(h.percentile(100), 100u);
  EXPECT_EQ(h.max(), 100u);
  EXPECT_EQ(h.min(), 1u);
  EXPECT_DOUBLE_EQ(h.mean(), 50.5);

  Histogram ten;
  for (uint64_t v : {5, 1, 9, 3, 7, 2, 8, 4, 6, 10}) ten.add(v);
  EXPECT_EQ(ten.percentile(50), 5u);   // rank ceil(5.0) = 5
  EXPECT_EQ(ten.percentile(99), 10u);  // rank ceil(9.9) = 10
  EXPECT_EQ(ten.percentile(1), 1u);
}

TEST(StatsRegistry, NestsDottedPathsAndScalesHistograms) {
  StatsRegistry stats;
  stats.counter("bus.masters.a.bytes").add(64);
  stats.counter("bus.masters.a.bytes_twice_test_guard");
  vp::Histogram& lat = stats.histogram("bus.masters.a.latency_ns", 1e-3);
  lat.add(1500);
  lat.add(2500);
  stats.value("ddr.model", [] { return "fixed_latency"; });
  const nlohmann::json j = stats.to_json();
  EXPECT_EQ(j["bus"]["masters"]["a"]["bytes"], 64);
  EXPECT_EQ(j["bus"]["masters"]["a"]["latency_ns"]["count"], 2);
  EXPECT_DOUBLE_EQ(j["bus"]["masters"]["a"]["latency_ns"]["p50"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["bus"]["masters"]["a"]["latency_ns"]["max"].get<double>(), 2.5);
  EXPECT_EQ(j["ddr"]["model"], "fixed_latency");
  EXPECT_THROW(stats.counter("bus.masters.a.bytes"), std::logic_error);
}

TEST(StatsRegistry, EmptyHistogramReportsNullsNotZeros) {
  StatsRegistry stats;
  stats.histogram("x.latency_ns");
  const nlohmann::json j = stats.to_json();
  EXPECT_EQ(j["x"]["latency_ns"]["count"], 0);
  EXPECT_TRUE(j["x"]["latency_ns"]["p99"].is_null());
}
