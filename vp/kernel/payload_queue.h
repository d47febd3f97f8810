// A payload event queue with tlm_utils::peq_with_get's behaviour and no
// allocation per entry: payloads scheduled at now + delay come out of
// get_next_transaction() once their time has come, in time order and, at
// equal times, in the order they were scheduled; the event is notified as
// peq_with_get notifies it (timed for a delay, immediately without one, and
// again for the next entry when the ones due are taken). Entries live in a
// binary heap in a vector that keeps its capacity, where peq_with_get's
// std::multimap allocates a tree node per notify — a few per bus
// transaction, which the interconnect and the DDR controller schedule by
// the million.
#pragma once

#include <algorithm>
#include <cstdint>
#include <systemc>
#include <vector>

namespace vp {

template <class Payload>
class PayloadEventQueue : public sc_core::sc_object {
 public:
  explicit PayloadEventQueue(const char* name) : sc_core::sc_object(name) {}

  void notify(Payload& payload, const sc_core::sc_time& delay) {
    push(sc_core::sc_time_stamp() + delay, payload);
    event_.notify(delay);
  }
  void notify(Payload& payload) {
    push(sc_core::sc_time_stamp(), payload);
    event_.notify();  // immediate, as peq_with_get
  }

  // The next payload due (call until it returns nullptr; then the event is
  // notified for the next entry, if any).
  Payload* get_next_transaction() {
    if (heap_.empty()) return nullptr;
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    if (heap_.front().at <= now) {
      Payload* p = heap_.front().payload;
      std::pop_heap(heap_.begin(), heap_.end(), Later{});
      heap_.pop_back();
      return p;
    }
    event_.notify(heap_.front().at - now);
    return nullptr;
  }

  sc_core::sc_event& get_event() { return event_; }
  size_t size() const { return heap_.size(); }

 private:
  struct Entry {
    sc_core::sc_time at;
    uint64_t order;  // scheduling order, for equal times
    Payload* payload;
  };
  struct Later {  // std::*_heap keep the largest on top: "largest" = due first
    bool operator()(const Entry& a, const Entry& b) const {
      return a.at != b.at ? a.at > b.at : a.order > b.order;
    }
  };
  void push(const sc_core::sc_time& at, Payload& payload) {
    heap_.push_back(Entry{at, next_order_++, &payload});
    std::push_heap(heap_.begin(), heap_.end(), Later{});
  }

  std::vector<Entry> heap_;
  uint64_t next_order_ = 0;
  sc_core::sc_event event_;
};

}  // namespace vp
