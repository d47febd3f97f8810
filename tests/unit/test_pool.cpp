// The in-flight bookkeeping of vp/kernel/pool.h: records come back reset and
// are reused, and a payload's record is found, replaced and taken exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "vp/kernel/background_queue.h"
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

// vp/kernel/background_queue.h: items done in order on one other thread,
// never more than the capacity waiting, all done by drain() and by the end.
TEST(BackgroundQueue, DoesItemsInOrderAtMostCapacityBehind) {
  std::vector<int> done;
  std::atomic<size_t> most_waiting{0};
  std::atomic<int> pushed{0};
  const std::thread::id caller = std::this_thread::get_id();
  bool other_thread = true;
  {
    vp::BackgroundQueue<int> queue(3, [&](int& item) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      if (std::this_thread::get_id() == caller) other_thread = false;
      most_waiting = std::max<size_t>(most_waiting,
                                      static_cast<size_t>(std::max(0, pushed.load() - item - 1)));
      done.push_back(item);
    });
    for (int i = 0; i < 20; ++i) {
      queue.push(i);
      ++pushed;
    }
    queue.drain();
    EXPECT_EQ(done.size(), 20u);
    for (int i = 20; i < 25; ++i) queue.push(i);
  }  // the destructor does what is left
  ASSERT_EQ(done.size(), 25u);
  for (int i = 0; i < 25; ++i) EXPECT_EQ(done[static_cast<size_t>(i)], i);
  EXPECT_LE(most_waiting.load(), 3u);
  EXPECT_TRUE(other_thread);
}
