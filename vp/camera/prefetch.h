// Frames a step ahead of the camera: while the simulation streams frame n,
// a host thread asks the source for frame n + 1 (rendering the synthetic
// room, decoding a data set's PNG), so the source's cost leaves the
// simulation's critical path on a machine with a second core. A source's
// frame is a pure function of (n, start time), so the frame taken from the
// prefetch is the one the source would have given: a request for another
// frame or time than the one prefetched waits for the prefetch, drops it and
// asks the source itself. The source is never called from two threads at
// once. One worker thread for the whole run (a thread per frame let
// per-thread library state pile up: RSS grew 2 kB a frame). No SystemC here.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "image_source.h"

namespace vp {

class FramePrefetcher {
 public:
  explicit FramePrefetcher(ImageSource& source) : source_(source) {}
  ~FramePrefetcher();
  FramePrefetcher(const FramePrefetcher&) = delete;
  FramePrefetcher& operator=(const FramePrefetcher&) = delete;

  // Frame n starting at start_s: the prefetched one when it is that frame,
  // else the source's. Throws what the source throws for that frame.
  SourceFrame frame(uint64_t n, double start_s);
  // Starts fetching frame n (starting at start_s) on the worker thread; a
  // prefetch still running is waited for and dropped first.
  void ahead(uint64_t n, double start_s);
  // Waits for and drops a prefetch.
  void drop();

  uint64_t hits() const { return hits_; }
  uint64_t misses() const { return misses_; }

 private:
  void work();
  void wait_idle(std::unique_lock<std::mutex>& lock);

  ImageSource& source_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread worker_;  // started by the first ahead()
  bool stop_ = false;
  // The request: frame n at start_s; `busy` while the worker fetches it,
  // then `ready` with the frame or the exception the source threw.
  bool requested_ = false, busy_ = false, ready_ = false;
  uint64_t n_ = 0;
  double start_s_ = 0;
  SourceFrame frame_;
  std::exception_ptr error_;
  uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace vp
