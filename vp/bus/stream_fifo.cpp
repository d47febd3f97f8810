#include "stream_fifo.h"

#include <algorithm>

namespace vp {

void StreamFifo::push(const uint8_t* in, size_t n, bool last) {
  bytes_.insert(bytes_.end(), in, in + n);
  if (last) packet_ends_.push_back(bytes_.size());
  data_ready.notify(sc_core::SC_ZERO_TIME);
}

size_t StreamFifo::pop(uint8_t* out, size_t max, bool* last) {
  size_t n = std::min(max, bytes_.size());
  *last = false;
  if (!packet_ends_.empty() && packet_ends_.front() <= n) {
    n = packet_ends_.front();
    *last = true;
  }
  std::copy_n(bytes_.begin(), n, out);
  bytes_.erase(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(n));
  for (size_t& end : packet_ends_) end -= n;
  if (*last) packet_ends_.pop_front();
  popped_total_ += n;
  if (n) space_freed.notify(sc_core::SC_ZERO_TIME);
  return n;
}

void StreamFifo::clear() {
  bytes_.clear();
  packet_ends_.clear();
  space_freed.notify(sc_core::SC_ZERO_TIME);
}

}  // namespace vp
