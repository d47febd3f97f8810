// AXI DMA (registers in regs.h): an MM2S channel that reads memory into an
// AXI4-Stream and an S2MM channel that writes a stream into memory, each in
// simple mode (SA/DA + LENGTH) or scatter-gather (descriptor chains from
// CURDESC to TAILDESC), with IOC, delay and error interrupts. Until vision
// IPs take the streams, MM2S feeds S2MM through a loopback FIFO (the usual
// DMA loopback test). One AXI master carries MM2S reads, S2MM writes and
// descriptor traffic (the IP's three masters merged into one HP port).
// Timing (README.md): bursts of max_burst_beats x bus width on the master
// with up to `outstanding` in flight; the stream moves stream_bytes per DMA
// clock; a transfer completes at the response of its last write.
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <deque>
#include <functional>
#include <memory>
#include <systemc>
#include <tlm>
#include <vector>

#include "vp/bus/axi_master.h"
#include "vp/config/scenario.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"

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

class AxiDma : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<AxiDma> socket;  // AXI4-Lite registers
  AxiMasterPort master;
  std::function<void()> on_mm2s_interrupt, on_s2mm_interrupt;

  AxiDma(sc_core::sc_module_name name, const DmaConfig& config, unsigned bus_bytes,
         StatsRegistry& stats, Tracer& tracer);

  // S2MM takes its stream from `source` (a vision IP's output) instead of the
  // MM2S loopback; MM2S's stream then goes to the loopback FIFO, unread.
  void take_s2mm_stream_from(StreamFifo& source) { s2mm_in_ = &source; }

 private:
  struct Channel {
    explicit Channel(bool is_s2mm) : s2mm(is_s2mm) {}
    bool s2mm;
    uint32_t cr = 0, sr = 0;  // sr: error and interrupt bits
    uint32_t curdesc = 0, taildesc = 0, addr = 0, length = 0;
    bool busy = false;          // a transfer or descriptor chain in progress
    bool error_halt = false;    // halted by an error until reset
    bool tail_pending = false;  // SG: descriptors to process up to taildesc
    uint32_t next_desc = 0;     // SG: where processing resumes
    bool resume_from_next = false;
    uint32_t completions = 0;  // SG: since the last IOC/delay interrupt
    sc_core::sc_event kick, delay_restart;
    uint64_t bytes = 0, transfers = 0;
  };
  struct Descriptor {
    uint32_t address, next, buffer, control, status;
  };
  struct ReadBurst {
    std::vector<uint8_t> data;
    bool done = false, last = false, error = false;
    tlm::tlm_response_status status = tlm::TLM_OK_RESPONSE;
  };

  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  uint32_t status(const Channel& c) const;
  void reset();
  void write_cr(Channel& c, uint32_t v);
  void raise(Channel& c, uint32_t irq_bits);
  void fail(Channel& c, uint32_t error_bits);
  void completed(Channel& c);
  bool fetch(Channel& c, uint32_t address, Descriptor& d);
  void write_status(Channel& c, const Descriptor& d, uint32_t status_word);
  // One buffer: MM2S reads [addr, addr + length) into the stream; S2MM writes
  // the stream into it until a packet end or the buffer is full. Returns the
  // bytes moved and whether a packet ended; false on an error.
  bool mm2s_buffer(Channel& c, uint32_t addr, uint32_t length, bool end_of_packet);
  bool s2mm_buffer(Channel& c, uint32_t addr, uint32_t length, uint32_t* received, bool* eof);
  void channel_thread(Channel& c);
  void mm2s_thread() { channel_thread(mm2s_); }
  void s2mm_thread() { channel_thread(s2mm_); }
  void mm2s_stream_out();
  void delay_thread(Channel& c);
  void mm2s_delay() { delay_thread(mm2s_); }
  void s2mm_delay() { delay_thread(s2mm_); }

  DmaConfig config_;
  unsigned burst_bytes_;
  ClockDomain clock_;
  Channel mm2s_{false}, s2mm_{true};
  StreamFifo loopback_;
  StreamFifo* s2mm_in_ = &loopback_;
  struct StreamWrite {  // an S2MM write, in issue order (AXI: same-ID responses in order)
    uint64_t stream_end;
    bool done = false;
    sc_core::sc_time at;
  };
  std::deque<StreamWrite> s2mm_in_flight_;
  std::deque<std::shared_ptr<ReadBurst>> staged_;  // MM2S reads in issue order
  sc_core::sc_event staged_event_;
  unsigned s2mm_writes_pending_ = 0;
  sc_core::sc_event s2mm_write_done_;
  bool s2mm_write_error_ = false;
  tlm::tlm_response_status s2mm_error_status_ = tlm::TLM_OK_RESPONSE;
  Tracer& tracer_;
  TraceTrack mm2s_track_, s2mm_track_;
};

}  // namespace vp
