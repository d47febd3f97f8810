// Work handed to a host thread of its own, at most `capacity` items behind
// the simulation (push waits when it is full, so memory stays flat): the
// depth images' PNG encoding, the gzip trace's compression. Items are done
// one at a time in the order pushed. Errors are the work function's to
// record. No SystemC here.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

namespace vp {

template <class Item>
class BackgroundQueue {
 public:
  BackgroundQueue(size_t capacity, std::function<void(Item&)> work)
      : capacity_(capacity), work_(std::move(work)) {}
  // Does every item still queued, then stops the thread.
  ~BackgroundQueue() { stop(); }
  BackgroundQueue(const BackgroundQueue&) = delete;
  BackgroundQueue& operator=(const BackgroundQueue&) = delete;

  // Queues an item (the thread starts with the first one).
  void push(Item item) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
    changed_.wait(lock, [this] { return items_.size() < capacity_; });
    items_.push_back(std::move(item));
    changed_.notify_all();
  }
  // Waits until every item pushed so far is done.
  void drain() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return items_.empty() && !busy_; });
  }
  // drain(), then ends the thread; push() may start it again.
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
    stopping_ = false;
  }

 private:
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [this] { return stopping_ || !items_.empty(); });
      if (items_.empty()) return;  // stopping, and nothing left
      Item item = std::move(items_.front());
      items_.pop_front();
      busy_ = true;
      changed_.notify_all();
      lock.unlock();
      work_(item);
      lock.lock();
      busy_ = false;
      changed_.notify_all();
    }
  }

  size_t capacity_;
  std::function<void(Item&)> work_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> items_;
  bool busy_ = false, stopping_ = false;
  std::thread thread_;
};

}  // namespace vp
