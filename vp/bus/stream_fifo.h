// An AXI4-Stream FIFO between a producer and a consumer (a vision IP's
// output and the AXI DMA's S2MM channel, the DMA's MM2S and its loopback).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <systemc>

namespace vp {

// An AXI4-Stream between a producer and a consumer: bytes with packet ends
// (tlast), a capacity, and events for data and space.
class StreamFifo {
 public:
  explicit StreamFifo(size_t capacity) : capacity_(capacity) {}
  size_t space() const { return capacity_ - bytes_.size(); }
  bool empty() const { return bytes_.empty(); }
  void push(const uint8_t* data, size_t n, bool last);
  // Up to `max` bytes, never past a packet end; `*last`: they end a packet.
  size_t pop(uint8_t* out, size_t max, bool* last);
  void clear();
  sc_core::sc_event data_ready, space_freed;

  // Stream position: bytes popped since construction.
  uint64_t popped_total() const { return popped_total_; }
  uint64_t pushed_total() const { return popped_total_ + bytes_.size(); }
  size_t size() const { return bytes_.size(); }
  // true: the producer pushes bytes at the stream's beat rate (the DMA's MM2S);
  // false: it pushes whole records at once and the consumer takes them at its
  // beat rate (an IP's output FIFO).
  bool producer_paced = true;
  // The consumer reports that the stream up to `position` (popped_total
  // terms) is in memory at `at`.
  std::function<void(uint64_t position, const sc_core::sc_time& at)> on_delivered;

 private:
  size_t capacity_;
  uint64_t popped_total_ = 0;
  std::deque<uint8_t> bytes_;
  std::deque<size_t> packet_ends_;  // positions (from the front) just past each packet's last byte
};

}  // namespace vp
