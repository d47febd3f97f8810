#include "prefetch.h"

namespace vp {

SourceFrame FramePrefetcher::frame(uint64_t n, double start_s) {
  if (pending_ && pending_->n == n && pending_->start_s == start_s) {
    std::future<SourceFrame> f = std::move(pending_->frame);
    pending_.reset();
    ++hits_;
    return f.get();  // rethrows the source's exception for this frame
  }
  drop();
  ++misses_;
  return source_.frame(n, start_s);
}

void FramePrefetcher::ahead(uint64_t n, double start_s) {
  drop();
  ImageSource& source = source_;
  pending_ = Pending{n, start_s, std::async(std::launch::async, [&source, n, start_s] {
                       return source.frame(n, start_s);
                     })};
}

void FramePrefetcher::drop() {
  if (!pending_) return;
  // A frame nobody asks for: its exception (a source that ran out) is not an error.
  pending_->frame.wait();
  pending_.reset();
}

}  // namespace vp
