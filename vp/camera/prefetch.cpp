#include "prefetch.h"

namespace vp {

FramePrefetcher::~FramePrefetcher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void FramePrefetcher::wait_idle(std::unique_lock<std::mutex>& lock) {
  changed_.wait(lock, [this] { return !requested_ && !busy_; });
}

SourceFrame FramePrefetcher::frame(uint64_t n, double start_s) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    wait_idle(lock);
    if (ready_ && n_ == n && start_s_ == start_s) {
      ready_ = false;
      ++hits_;
      if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
      return std::move(frame_);
    }
    // Another frame or time: the prefetch is dropped (its failure too: a
    // frame nobody asks for is not an error).
    ready_ = false;
    error_ = nullptr;
    frame_ = SourceFrame();
  }
  ++misses_;
  return source_.frame(n, start_s);
}

void FramePrefetcher::ahead(uint64_t n, double start_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  wait_idle(lock);
  if (!worker_.joinable()) worker_ = std::thread([this] { work(); });
  ready_ = false;
  error_ = nullptr;
  n_ = n;
  start_s_ = start_s;
  requested_ = true;
  changed_.notify_all();
}

void FramePrefetcher::drop() {
  std::unique_lock<std::mutex> lock(mutex_);
  wait_idle(lock);
  ready_ = false;
  error_ = nullptr;
  frame_ = SourceFrame();
}

void FramePrefetcher::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stop_ || requested_; });
    if (stop_) return;
    requested_ = false;
    busy_ = true;
    const uint64_t n = n_;
    const double start_s = start_s_;
    lock.unlock();
    SourceFrame f;
    std::exception_ptr error;
    try {
      f = source_.frame(n, start_s);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    frame_ = std::move(f);
    error_ = error;
    busy_ = false;
    ready_ = true;
    changed_.notify_all();
  }
}

}  // namespace vp
