// The in-flight bookkeeping of vp/kernel/pool.h: records come back reset and
// are reused, and a payload's record is found, replaced and taken exactly.
#include <gtest/gtest.h>
#include <tlm_utils/peq_with_get.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <systemc>
#include <thread>
#include <vector>

#include "vp/kernel/background_queue.h"
#include "vp/kernel/payload_queue.h"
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

// PayloadEventQueue against tlm_utils::peq_with_get: the same payloads at
// the same times in the same order, for a schedule with equal times, zero
// delays, immediate notifications and entries added while others are due.
// (Not the delta cycle: a payload scheduled with no delay is taken in the
// same delta or the next depending on whether its consumer has run yet,
// which is the kernel's process order, the same for either queue, but not
// between two modules of one simulation.)
namespace {
struct Item {
  int id = 0;
};
struct Taken {
  int id;
  uint64_t time_ps;
  bool operator==(const Taken& o) const { return id == o.id && time_ps == o.time_ps; }
};

template <class Queue>
struct QueueUser : sc_core::sc_module {
  Queue queue;
  std::vector<Item>& items;
  std::vector<Taken> taken;
  QueueUser(sc_core::sc_module_name n, std::vector<Item>& i) : sc_module(n), queue("q"), items(i) {
    SC_HAS_PROCESS(QueueUser);
    SC_THREAD(produce);
    SC_THREAD(consume);
  }
  void produce() {
    // A fixed pseudo-random schedule (the same for both queues).
    uint32_t state = 12345;
    auto next = [&state] { return state = state * 1103515245u + 12345u; };
    for (size_t k = 0; k < items.size(); ++k) {
      const uint32_t r = next() >> 8;
      if (r % 7 == 0) {
        queue.notify(items[k]);  // immediate
      } else {
        queue.notify(items[k], sc_core::sc_time((r % 5) * 10.0, sc_core::SC_NS));  // 0..40 ns
      }
      if (r % 3 == 0) wait(sc_core::sc_time(10, sc_core::SC_NS));
      if (r % 11 == 0) wait(sc_core::SC_ZERO_TIME);
    }
  }
  void consume() {
    while (true) {
      wait(queue.get_event());
      while (Item* i = queue.get_next_transaction())
        taken.push_back(Taken{i->id, sc_core::sc_time_stamp().value()});
    }
  }
};
}  // namespace

TEST(PayloadEventQueue, GivesWhatPeqWithGetGivesWhenItGivesIt) {
  std::vector<Item> a(500), b(500);
  for (int k = 0; k < 500; ++k) a[k].id = b[k].id = k;
  QueueUser<vp::PayloadEventQueue<Item>> ours("ours", a);
  QueueUser<tlm_utils::peq_with_get<Item>> reference("reference", b);
  sc_core::sc_start();
  ASSERT_EQ(ours.taken.size(), 500u);
  ASSERT_EQ(ours.taken.size(), reference.taken.size());
  for (size_t k = 0; k < ours.taken.size(); ++k) {
    ASSERT_TRUE(ours.taken[k] == reference.taken[k])
        << "entry " << k << ": payload " << ours.taken[k].id << " at " << ours.taken[k].time_ps
        << " ps; peq_with_get: payload " << reference.taken[k].id << " at "
        << reference.taken[k].time_ps << " ps";
  }
  EXPECT_EQ(ours.queue.size(), 0u);
}
