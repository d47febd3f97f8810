// Frames a step ahead of the camera: while the simulation streams frame n,
// a host thread asks the source for frame n + 1 (rendering the synthetic
// room, decoding a data set's PNG), so the source's cost leaves the
// simulation's critical path on a machine with a second core. A source's
// frame is a pure function of (n, start time), so the frame taken from the
// prefetch is the one the source would have given: a request for another
// frame or time than the one prefetched waits for the prefetch, drops it and
// asks the source itself. The source is never called from two threads at
// once. No SystemC here.
#pragma once

#include <cstdint>
#include <future>
#include <optional>

#include "image_source.h"

namespace vp {

class FramePrefetcher {
 public:
  explicit FramePrefetcher(ImageSource& source) : source_(source) {}
  ~FramePrefetcher() { drop(); }
  FramePrefetcher(const FramePrefetcher&) = delete;
  FramePrefetcher& operator=(const FramePrefetcher&) = delete;

  // Frame n starting at start_s: the prefetched one when it is that frame,
  // else the source's. Throws what the source throws for that frame.
  SourceFrame frame(uint64_t n, double start_s);
  // Starts fetching frame n (starting at start_s) on a host thread; a
  // prefetch still running is waited for and dropped first.
  void ahead(uint64_t n, double start_s);
  // Waits for and drops a prefetch (the run ends: no thread outlives it).
  void drop();

  uint64_t hits() const { return hits_; }
  uint64_t misses() const { return misses_; }

 private:
  ImageSource& source_;
  struct Pending {
    uint64_t n;
    double start_s;
    std::future<SourceFrame> frame;
  };
  std::optional<Pending> pending_;
  uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace vp
