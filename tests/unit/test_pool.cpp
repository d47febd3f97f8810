// The in-flight bookkeeping of vp/kernel/pool.h: records come back reset and
// are reused, and a payload's record is found, replaced and taken exactly.
#include <gtest/gtest.h>

#include <stdexcept>

#include "vp/kernel/pool.h"

namespace {
struct Record {
  int value = 7;
  bool used = false;
};
}  // namespace

TEST(ObjectPool, ARecordComesBackResetAndIsReused) {
  vp::ObjectPool<Record> pool;
  Record* a = pool.acquire();
  EXPECT_EQ(a->value, 7);
  a->value = 42;
  a->used = true;
  pool.release(a);
  Record* b = pool.acquire();
  EXPECT_EQ(b, a);  // reused, not allocated again
  EXPECT_EQ(b->value, 7);
  EXPECT_FALSE(b->used);
  Record* c = pool.acquire();
  EXPECT_NE(c, b);
  EXPECT_EQ(pool.allocated(), 2u);
}

TEST(InFlightMap, FindsReplacesAndTakesByKey) {
  vp::InFlightMap<int, Record> map;
  int k1 = 0, k2 = 0, k3 = 0;
  Record r1, r2, r3;
  map.insert(&k1, &r1);
  map.insert(&k2, &r2);
  map.insert(&k3, &r3);
  EXPECT_EQ(map.at(&k2), &r2);
  map.insert(&k2, &r1);  // a key already present: its value replaced
  EXPECT_EQ(map.size(), 3u);
  EXPECT_EQ(map.take(&k1), &r1);  // the last entry moves into its place
  EXPECT_EQ(map.at(&k3), &r3);
  EXPECT_EQ(map.at(&k2), &r1);
  EXPECT_EQ(map.size(), 2u);
  EXPECT_THROW(map.at(&k1), std::out_of_range);
  EXPECT_THROW(map.take(&k1), std::out_of_range);
}
