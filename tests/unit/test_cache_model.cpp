// The cache's tag model against hand-worked sequences: a 1 KiB, 2-way cache
// of 32-byte lines has 16 sets, so addresses 512 bytes apart share a set.
#include <gtest/gtest.h>

#include "vp/cpu/cache_model.h"

namespace {
constexpr uint64_t kSetStride = 512;  // 16 sets x 32 bytes
}

TEST(CacheModel, GeometryFollowsSizeWaysAndLine) {
  const vp::CacheModel c(512 * 1024, 8, 32);
  EXPECT_EQ(c.sets(), 2048u);
  EXPECT_EQ(c.line_bytes(), 32u);
  EXPECT_EQ(c.line_address(0x1234567), 0x1234560u);
}

TEST(CacheModel, AMissFillsTheLineAndLaterAccessesToItHit) {
  vp::CacheModel c(1024, 2, 32);
  const auto first = c.access(0x1008, false);
  EXPECT_FALSE(first.hit);
  EXPECT_EQ(first.fill_line, 0x1000u);
  EXPECT_FALSE(first.writeback);
  EXPECT_TRUE(c.access(0x1000, false).hit);
  EXPECT_TRUE(c.access(0x101F, true).hit);
  EXPECT_FALSE(c.access(0x1020, false).hit);  // the next line
  EXPECT_EQ(c.hits(), 2u);
  EXPECT_EQ(c.misses(), 2u);
}

TEST(CacheModel, TheLeastRecentlyUsedWayIsEvictedAndWrittenBackIfDirty) {
  vp::CacheModel c(1024, 2, 32);
  const uint64_t a = 0x0, b = a + kSetStride, d = a + 2 * kSetStride;
  c.access(a, true);   // miss, dirty
  c.access(b, false);  // miss, clean; the set is full
  c.access(a, false);  // hit: b is now least recently used
  auto o = c.access(d, false);
  EXPECT_FALSE(o.hit);
  EXPECT_FALSE(o.writeback);  // b was clean
  EXPECT_EQ(o.fill_line, d);
  o = c.access(b, false);  // a is least recently used now, and dirty
  EXPECT_FALSE(o.hit);
  EXPECT_TRUE(o.writeback);
  EXPECT_EQ(o.writeback_line, a);
  EXPECT_EQ(o.fill_line, b);
  EXPECT_EQ(c.writebacks(), 1u);
}

TEST(CacheModel, AWriteHitMakesACleanLineDirty) {
  vp::CacheModel c(1024, 1, 32);
  c.access(0x40, false);
  c.access(0x44, true);
  const auto o = c.access(0x40 + kSetStride * 2, false);  // direct-mapped: same set
  EXPECT_TRUE(o.writeback);
  EXPECT_EQ(o.writeback_line, 0x40u);
}
