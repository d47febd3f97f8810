#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "vp/kernel/stats.h"

using vp::Histogram;
using vp::StatsRegistry;

TEST(ExactHistogram, PercentilesAreExactNearestRank) {
  vp::ExactHistogram h;
  for (uint64_t v = 100; v >= 1; --v) h.add(v);  // 1..100 in reverse order
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.percentile(50), 50u);
  EXPECT_EQ(h.percentile(99), 99u);
  EXPECT_EQ(h.percentile(100), 100u);
  EXPECT_EQ(h.max(), 100u);
  EXPECT_EQ(h.min(), 1u);
  EXPECT_DOUBLE_EQ(h.mean(), 50.5);

  vp::ExactHistogram ten;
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

TEST(Histogram, BucketsAreExactBelow256ThenLogLinear) {
  for (uint64_t v = 0; v < 256; ++v) {
    EXPECT_EQ(Histogram::bucket_of(v), v);
    EXPECT_EQ(Histogram::bucket_width(v), 1u);
  }
  // [256, 512) in buckets of 2, [512, 1024) of 4, ...: 128 per power of two.
  EXPECT_EQ(Histogram::bucket_of(256), 256u);
  EXPECT_EQ(Histogram::bucket_of(257), 256u);
  EXPECT_EQ(Histogram::bucket_of(511), 383u);
  EXPECT_EQ(Histogram::bucket_of(512), 384u);
  EXPECT_EQ(Histogram::bucket_low(384), 512u);
  EXPECT_EQ(Histogram::bucket_width(384), 4u);
  EXPECT_EQ(Histogram::bucket_of(~uint64_t{0}), 256u + 55u * 128u + 127u);  // the last of 7,424
  // Every bucket holds exactly the values that map to it.
  for (size_t b = 250; b < 7424; b += 37) {
    const uint64_t low = Histogram::bucket_low(b), width = Histogram::bucket_width(b);
    EXPECT_EQ(Histogram::bucket_of(low), b);
    EXPECT_EQ(Histogram::bucket_of(low + width - 1), b);
    if (b + 1 < 7424) {
      EXPECT_EQ(Histogram::bucket_of(low + width), b + 1);
    }
  }
}

TEST(Histogram, PercentilesAreWithinTheDocumentedErrorOfTheExactOnes) {
  // A million latencies spread over six decades, against the exact
  // nearest-rank percentiles; count, min, max and mean exact.
  std::mt19937_64 random(15);
  std::vector<uint64_t> samples;
  Histogram h;
  vp::ExactHistogram exact;
  long double sum = 0;
  for (int i = 0; i < 1000000; ++i) {
    const uint64_t v =
        static_cast<uint64_t>(std::exp2(std::uniform_real_distribution<>(0, 20)(random)));
    h.add(v);
    exact.add(v);
    sum += v;
  }
  EXPECT_EQ(h.count(), 1000000u);
  EXPECT_EQ(h.min(), exact.min());
  EXPECT_EQ(h.max(), exact.max());
  EXPECT_DOUBLE_EQ(h.mean(), static_cast<double>(sum / 1000000));
  for (const double p : {1.0, 10.0, 50.0, 90.0, 99.0, 99.9, 100.0}) {
    const double want = static_cast<double>(exact.percentile(p));
    const double got = static_cast<double>(h.percentile(p));
    EXPECT_LE(std::abs(got - want), Histogram::kPercentileRelativeError * want + 1e-9) << p;
  }
  // Above 256 a percentile is the middle of its bucket: 1023 is in
  // [1020, 1024), reported as 1022 (the bucket's low end would be wrong by
  // up to 1/128), and never outside [min, max].
  Histogram top;
  top.add(512);
  for (int i = 0; i < 100; ++i) top.add(1023);
  EXPECT_EQ(top.percentile(50), 1022u);
  EXPECT_EQ(top.percentile(0.5), 514u);  // the rank-1 sample 512: the middle of [512, 516)
  Histogram one_value;
  one_value.add(1023);
  EXPECT_EQ(one_value.percentile(50), 1023u);  // the middle 1022 is below min
  // Below 256 the counts are exact, so are the percentiles.
  Histogram small;
  for (uint64_t v = 100; v >= 1; --v) small.add(v);
  EXPECT_EQ(small.percentile(50), 50u);
  EXPECT_EQ(small.percentile(99), 99u);
}
