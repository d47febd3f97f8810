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

#include <deque>
#include <functional>
#include <memory>
#include <systemc>
#include <tlm>
#include <vector>

#include "vp/bus/axi_master.h"
#include "vp/bus/device.h"
#include "vp/bus/stream_fifo.h"
#include "vp/kernel/clock.h"
#include "vp/periph/axi_dma/dma_config.h"

namespace vp {

// irq: mm2s_introut; irq_s2mm: s2mm_introut (a rising edge per interrupt).
class AxiDma : public Device {
 public:
  AxiMasterPort master;
  InterruptLine irq_s2mm;

  AxiDma(sc_core::sc_module_name name, const Services& services, const DmaConfig& config,
         unsigned bus_bytes);

  // S2MM takes its stream from `source` (a vision IP's output) instead of the
  // MM2S loopback; MM2S's stream then goes to the loopback FIFO, unread.
  void take_s2mm_stream_from(StreamFifo& source) { s2mm_in_ = &source; }

 private:
  struct Channel {
    Channel(bool is_s2mm, RegisterBank& regs, uint32_t base);
    bool s2mm;
    uint32_t base;      // its registers' offset: DMA_MM2S or DMA_S2MM
    uint32_t &cr, &sr;  // sr: error and interrupt bits
    uint32_t &curdesc, &taildesc, &addr, &length;
    bool busy = false;          // a transfer or descriptor chain in progress
    bool error_halt = false;    // halted by an error until reset
    bool tail_pending = false;  // SG: descriptors to process up to taildesc
    uint32_t next_desc = 0;     // SG: where processing resumes
    bool resume_from_next = false;
    uint32_t completions = 0;  // SG: since the last IOC/delay interrupt
    sc_core::sc_event kick, delay_restart;
    uint64_t bytes = 0, transfers = 0;
    WaveSignal* busy_wave = nullptr;  // waves.vcd: the channel's thread at work
  };
  struct Descriptor {
    uint32_t address, next, buffer, control, status;
  };
  struct ReadBurst {
    std::vector<uint8_t> data;
    bool done = false, last = false, error = false;
    tlm::tlm_response_status status = tlm::TLM_OK_RESPONSE;
  };

  uint32_t status(const Channel& c) const;
  void reset();
  void write_cr(Channel& c, uint32_t old);
  void write_register(Channel& c, uint32_t reg, const RegisterEvent& e);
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
  ClockDomain clock_;
  Channel mm2s_, s2mm_;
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
  TraceTrack mm2s_track_, s2mm_track_;
};

}  // namespace vp
