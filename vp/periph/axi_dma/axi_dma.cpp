#include "axi_dma.h"

#include <algorithm>
#include <cstring>

#include "regs.h"
#include "vp/periph/component.h"

namespace vp {

namespace {
constexpr uint32_t kErrorBits = DMA_SR_INT_ERR | DMA_SR_SLV_ERR | DMA_SR_DEC_ERR |
                                DMA_SR_SG_INT_ERR | DMA_SR_SG_SLV_ERR | DMA_SR_SG_DEC_ERR;
constexpr RegisterInfo kRegisters[] = {DMA_REGISTERS(SLAMVP_REGISTER)};

// DECERR (no target at the address) or SLVERR (the target failed), as status bits.
uint32_t error_bits(tlm::tlm_response_status status, uint32_t decode, uint32_t slave) {
  return status == tlm::TLM_ADDRESS_ERROR_RESPONSE ? decode : slave;
}

uint32_t word(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
}  // namespace

// --- the DMA -----------------------------------------------------------------------------

AxiDma::Channel::Channel(bool is_s2mm, RegisterBank& regs, uint32_t base_offset)
    : s2mm(is_s2mm),
      base(base_offset),
      cr(regs.at(base_offset + DMA_CR)),
      sr(regs.at(base_offset + DMA_SR)),
      curdesc(regs.at(base_offset + DMA_CURDESC)),
      taildesc(regs.at(base_offset + DMA_TAILDESC)),
      addr(regs.at(base_offset + DMA_ADDR)),
      length(regs.at(base_offset + DMA_LENGTH)) {}

AxiDma::AxiDma(sc_core::sc_module_name name, const Services& services, const DmaConfig& config,
               unsigned bus_bytes)
    : Device(name, services, kRegisters),
      master(services, basename(), bus_bytes, config.outstanding, config.max_burst_beats),
      config_(config),
      clock_(std::string(this->name()) + ".clock", config.clock),
      mm2s_(false, regs_, DMA_MM2S),
      s2mm_(true, regs_, DMA_S2MM),
      loopback_(config.loopback_fifo.bytes),
      mm2s_track_(track("mm2s")),
      s2mm_track_(track("s2mm")) {
  add_interrupt_output(irq_s2mm);
  for (Channel* c : {&mm2s_, &s2mm_}) {
    c->busy_wave = wave(std::string(c->s2mm ? "s2mm" : "mm2s") + ".busy");
    const std::string p = stat(c->s2mm ? "s2mm" : "mm2s");
    stats_.value(p + ".bytes", [c] { return c->bytes; });
    stats_.value(p + ".transfers", [c] { return c->transfers; });
    stats_.value(p + ".status", [this, c] { return static_cast<uint64_t>(status(*c)); });
    regs_.compute(c->base + DMA_SR, [this, c](const RegisterEvent&) { return status(*c); });
    for (const uint32_t reg : {DMA_CR, DMA_CURDESC, DMA_TAILDESC, DMA_LENGTH})
      regs_.on_write(c->base + reg,
                     [this, c, reg](const RegisterEvent& e) { write_register(*c, reg, e); });
  }
  SC_HAS_PROCESS(AxiDma);
  SC_THREAD(mm2s_thread);
  SC_THREAD(s2mm_thread);
  SC_THREAD(mm2s_stream_out);
  SC_THREAD(mm2s_delay);
  SC_THREAD(s2mm_delay);
}

uint32_t AxiDma::status(const Channel& c) const {
  const bool halted = !(c.cr & DMA_CR_RS) || c.error_halt;
  const bool idle = !halted && !c.busy && !c.tail_pending;
  return c.sr | (halted ? DMA_SR_HALTED : 0u) | (idle ? DMA_SR_IDLE : 0u) |
         (config_.scatter_gather ? DMA_SR_SG_INCLD : 0u);
}

void AxiDma::reset() {
  regs_.reset();
  for (Channel* c : {&mm2s_, &s2mm_}) {
    c->error_halt = c->tail_pending = c->resume_from_next = false;
    c->completions = 0;
  }
  loopback_.clear();
}

void AxiDma::raise(Channel& c, uint32_t irq_bits) {
  c.sr |= irq_bits;
  const bool enabled = ((irq_bits & DMA_SR_IOC_IRQ) && (c.cr & DMA_CR_IOC_IRQ_EN)) ||
                       ((irq_bits & DMA_SR_DLY_IRQ) && (c.cr & DMA_CR_DLY_IRQ_EN)) ||
                       ((irq_bits & DMA_SR_ERR_IRQ) && (c.cr & DMA_CR_ERR_IRQ_EN));
  if (!enabled) return;
  (c.s2mm ? irq_s2mm : irq).raise();
}

void AxiDma::fail(Channel& c, uint32_t error_bits) {
  // An error halts the channel (PG021): Halted until a reset.
  c.sr |= error_bits;
  c.error_halt = true;
  c.busy = false;
  c.tail_pending = false;
  raise(c, DMA_SR_ERR_IRQ);
}

void AxiDma::completed(Channel& c) {
  ++c.transfers;
  if (!config_.scatter_gather) {
    raise(c, DMA_SR_IOC_IRQ);
    return;
  }
  const uint32_t threshold = std::max(1u, (c.cr >> DMA_CR_IRQ_THRESHOLD_SHIFT) & 0xFFu);
  if (++c.completions >= threshold) {
    c.completions = 0;
    raise(c, DMA_SR_IOC_IRQ);
  } else {
    c.delay_restart.notify(sc_core::SC_ZERO_TIME);
  }
}

void AxiDma::delay_thread(Channel& c) {
  // The delay timer: IRQDelay x 125 DMA clocks after the last completion, if
  // completions below the threshold are waiting, a delay interrupt.
  while (true) {
    wait(c.delay_restart);
    while (true) {
      const uint32_t delay = (c.cr >> DMA_CR_IRQ_DELAY_SHIFT) & 0xFFu;
      if (delay == 0 || c.completions == 0) break;
      wait(clock_.cycles(125ull * delay), c.delay_restart);
      if (c.delay_restart.triggered()) continue;  // another completion: the timer starts again
      if (c.completions > 0) {
        c.completions = 0;
        raise(c, DMA_SR_DLY_IRQ);
      }
      break;
    }
  }
}

void AxiDma::write_cr(Channel& c, uint32_t old) {
  if (c.cr & DMA_CR_RESET) {
    reset();
    return;
  }
  if (!(c.cr & DMA_CR_RS)) c.tail_pending = false;  // stop after the transfer in progress
  if (!(old & DMA_CR_RS) && (c.cr & DMA_CR_RS)) c.resume_from_next = false;
}

void AxiDma::write_register(Channel& c, uint32_t reg, const RegisterEvent& e) {
  // Running as the write found it (a CR write changes it only for what follows).
  const bool running = ((reg == DMA_CR ? e.old : c.cr) & DMA_CR_RS) && !c.error_halt;
  switch (reg) {
    case DMA_CR:
      write_cr(c, e.old);
      break;
    case DMA_CURDESC:
      if (running) c.curdesc = e.old;  // only while halted (PG021)
      break;
    case DMA_TAILDESC:
      if (running && config_.scatter_gather) {
        c.tail_pending = true;
        c.kick.notify(sc_core::SC_ZERO_TIME);
      }
      break;
    case DMA_LENGTH:
      if (running && !config_.scatter_gather) {
        if (c.length == 0) {
          fail(c, DMA_SR_INT_ERR);
        } else {
          c.busy = true;
          c.kick.notify(sc_core::SC_ZERO_TIME);
        }
      }
      break;
  }
}

bool AxiDma::fetch(Channel& c, uint32_t address, Descriptor& d) {
  uint8_t bytes[0x20];
  tlm::tlm_response_status status = tlm::TLM_OK_RESPONSE;
  bool done = false;
  sc_core::sc_event arrived;
  master.read(address, bytes, sizeof bytes,
              [&](const tlm::tlm_generic_payload& gp, const sc_core::sc_time& at) {
                status = gp.get_response_status();
                done = true;
                arrived.notify(at - sc_core::sc_time_stamp());
              });
  while (!done) wait(arrived);
  if (status != tlm::TLM_OK_RESPONSE) {
    fail(c, error_bits(status, DMA_SR_SG_DEC_ERR, DMA_SR_SG_SLV_ERR));
    return false;
  }
  d = Descriptor{address, word(bytes + DMA_BD_NXTDESC), word(bytes + DMA_BD_BUFFER),
                 word(bytes + DMA_BD_CONTROL), word(bytes + DMA_BD_STATUS)};
  if (d.status & DMA_BD_STATUS_CMPLT) {  // a descriptor already used: the driver's bug
    fail(c, DMA_SR_SG_INT_ERR);
    return false;
  }
  return true;
}

void AxiDma::write_status(Channel& c, const Descriptor& d, uint32_t status_word) {
  uint8_t bytes[4];
  std::memcpy(bytes, &status_word, 4);
  bool done = false;
  tlm::tlm_response_status status = tlm::TLM_OK_RESPONSE;
  sc_core::sc_event written;
  master.write(d.address + DMA_BD_STATUS, bytes, 4,
               [&](const tlm::tlm_generic_payload& gp, const sc_core::sc_time& at) {
                 status = gp.get_response_status();
                 done = true;
                 written.notify(at - sc_core::sc_time_stamp());
               });
  while (!done) wait(written);
  if (status != tlm::TLM_OK_RESPONSE)
    fail(c, error_bits(status, DMA_SR_SG_DEC_ERR, DMA_SR_SG_SLV_ERR));
}

bool AxiDma::mm2s_buffer(Channel& c, uint32_t addr, uint32_t length, bool end_of_packet) {
  for (uint32_t done = 0; done < length;) {
    // A burst at most, and never across a 4 KiB boundary.
    const uint32_t to_boundary = 4096 - ((addr + done) & 4095u);
    const uint32_t n = std::min({master.burst_bytes(), length - done, to_boundary});
    while (staged_.size() >= config_.outstanding) wait(staged_event_);  // read-data buffer full
    auto burst = std::make_shared<ReadBurst>();
    burst->data.resize(n);
    burst->last = end_of_packet && done + n == length;
    staged_.push_back(burst);
    master.read(addr + done, burst->data.data(), n,
                [this, burst](const tlm::tlm_generic_payload& gp, const sc_core::sc_time& at) {
                  burst->done = true;
                  burst->error = gp.is_response_error();
                  burst->status = gp.get_response_status();
                  staged_event_.notify(at - sc_core::sc_time_stamp());
                });
    done += n;
  }
  // The buffer is done when its last byte has gone into the stream.
  while (!staged_.empty()) wait(staged_event_);
  if (c.error_halt) return false;
  c.bytes += length;
  return true;
}

void AxiDma::mm2s_stream_out() {
  // Read data leaves in issue order, stream_bytes per DMA clock, when the stream has room.
  const unsigned width = static_cast<unsigned>(config_.stream_bytes);
  while (true) {
    while (staged_.empty() || !staged_.front()->done) wait(staged_event_);
    std::shared_ptr<ReadBurst> b = staged_.front();
    if (b->error) {
      staged_.clear();
      fail(mm2s_, error_bits(b->status, DMA_SR_DEC_ERR, DMA_SR_SLV_ERR));
      staged_event_.notify(sc_core::SC_ZERO_TIME);
      continue;
    }
    while (loopback_.space() < b->data.size()) wait(loopback_.space_freed);
    const uint64_t beats = (b->data.size() + width - 1) / width;
    wait(clock_.cycles(beats));
    loopback_.push(b->data.data(), b->data.size(), b->last);
    staged_.pop_front();
    staged_event_.notify(sc_core::SC_ZERO_TIME);
  }
}

bool AxiDma::s2mm_buffer(Channel& c, uint32_t addr, uint32_t length, uint32_t* received,
                         bool* eof) {
  *received = 0;
  *eof = false;
  std::vector<uint8_t> chunk(master.burst_bytes());
  StreamFifo& in = *s2mm_in_;
  while (*received < length && !*eof) {
    while (in.empty()) wait(in.data_ready);
    // An IP pushes its records at its clock's times (the first delta): let all
    // of this instant's in before taking them, whatever order the processes ran in.
    if (!in.producer_paced) wait(sc_core::SC_ZERO_TIME);
    const uint32_t to_boundary = 4096 - ((addr + *received) & 4095u);
    const uint32_t want = std::min({master.burst_bytes(), length - *received, to_boundary});
    bool last = false;
    const auto n = static_cast<uint32_t>(in.pop(chunk.data(), want, &last));
    const uint64_t stream_end = in.popped_total();
    // From a source that does not pace itself the bytes cross the stream now,
    // stream_bytes per clock; the burst goes out when its last beat is in.
    if (!in.producer_paced)
      wait(clock_.cycles((n + config_.stream_bytes - 1) / config_.stream_bytes));
    ++s2mm_writes_pending_;
    s2mm_in_flight_.push_back({stream_end, false, sc_core::SC_ZERO_TIME});
    StreamWrite* slot = &s2mm_in_flight_.back();
    master.write(addr + *received, chunk.data(), n,
                 [this, slot](const tlm::tlm_generic_payload& gp, const sc_core::sc_time& at) {
                   --s2mm_writes_pending_;
                   if (gp.is_response_error()) {
                     s2mm_write_error_ = true;
                     s2mm_error_status_ = gp.get_response_status();
                   }
                   slot->done = true;
                   slot->at = at;
                   // The stream is in memory up to the last of the writes answered in order.
                   sc_core::sc_time by = at;
                   while (!s2mm_in_flight_.empty() && s2mm_in_flight_.front().done) {
                     const StreamWrite w = s2mm_in_flight_.front();
                     s2mm_in_flight_.pop_front();
                     by = std::max(by, w.at);
                     if (s2mm_in_->on_delivered) s2mm_in_->on_delivered(w.stream_end, by);
                   }
                   s2mm_write_done_.notify(at - sc_core::sc_time_stamp());
                 });
    *received += n;
    *eof = last;
  }
  while (s2mm_writes_pending_ > 0) wait(s2mm_write_done_);
  if (s2mm_write_error_) {
    s2mm_write_error_ = false;
    fail(c, error_bits(s2mm_error_status_, DMA_SR_DEC_ERR, DMA_SR_SLV_ERR));
    return false;
  }
  c.bytes += *received;
  return true;
}

void AxiDma::channel_thread(Channel& c) {
  sc_core::sc_time started;
  while (true) {
    if (c.busy_wave) c.busy_wave->set(0);
    while (!(c.busy || c.tail_pending) || c.error_halt) wait(c.kick);
    started = sc_core::sc_time_stamp();
    if (c.busy_wave) c.busy_wave->set(1);  // moving data (or descriptors) from now
    if (!config_.scatter_gather) {
      // Simple mode: one buffer, one packet.
      uint32_t received = 0;
      bool eof = false;
      const bool ok = c.s2mm ? s2mm_buffer(c, c.addr, c.length, &received, &eof)
                             : mm2s_buffer(c, c.addr, c.length, true);
      if (ok && c.s2mm && !eof) {
        // The packet is longer than the buffer: PG021's DMAIntErr.
        fail(c, DMA_SR_INT_ERR);
        continue;
      }
      if (!ok) continue;
      if (c.s2mm) c.length = received;
      c.busy = false;
      tracer_.complete(TraceCategory::Memory, c.s2mm ? s2mm_track_ : mm2s_track_, "transfer",
                       started, sc_core::sc_time_stamp(), {{"addr", format_hex(c.addr)}});
      completed(c);
      continue;
    }
    // Scatter-gather: descriptors from CURDESC (or after the last tail) to TAILDESC.
    c.busy = true;
    uint32_t address = c.resume_from_next ? c.next_desc : c.curdesc;
    while (c.tail_pending && !c.error_halt && (c.cr & DMA_CR_RS)) {
      c.curdesc = address;
      Descriptor d;
      if (!fetch(c, address, d)) break;
      const uint32_t length = d.control & DMA_LENGTH_MASK;
      uint32_t status_word = 0;
      if (length == 0) {
        write_status(c, d, DMA_BD_STATUS_INT_ERR | DMA_BD_STATUS_CMPLT);
        fail(c, DMA_SR_INT_ERR);
        break;
      }
      const sc_core::sc_time begun = sc_core::sc_time_stamp();
      if (c.s2mm) {
        uint32_t received = 0;
        bool eof = false;
        if (!s2mm_buffer(c, d.buffer, length, &received, &eof)) {
          write_status(c, d, DMA_BD_STATUS_DEC_ERR | DMA_BD_STATUS_CMPLT);
          break;
        }
        status_word = received | (eof ? DMA_BD_STATUS_EOF : 0u) | DMA_BD_STATUS_CMPLT;
      } else {
        if (!mm2s_buffer(c, d.buffer, length, (d.control & DMA_BD_CONTROL_EOF) != 0)) {
          write_status(c, d, DMA_BD_STATUS_DEC_ERR | DMA_BD_STATUS_CMPLT);
          break;
        }
        status_word = length | DMA_BD_STATUS_CMPLT;
      }
      write_status(c, d, status_word);
      if (c.error_halt) break;
      tracer_.complete(TraceCategory::Memory, c.s2mm ? s2mm_track_ : mm2s_track_, "descriptor",
                       begun, sc_core::sc_time_stamp(),
                       {{"desc", format_hex(d.address)}, {"bytes", static_cast<uint64_t>(length)}});
      completed(c);
      c.next_desc = d.next & ~0x3Fu;
      c.resume_from_next = true;
      if (d.address == c.taildesc && !(c.cr & DMA_CR_CYCLIC)) {
        c.tail_pending = false;  // idle at the tail; a new TAILDESC continues after it
        break;
      }
      address = c.next_desc;
    }
    c.busy = false;
  }
}

}  // namespace vp

namespace vp {

std::unique_ptr<Device> make_dma(PlatformContext& platform, const config::ComponentConfig& c) {
  const DmaConfig& config = config_of<DmaConfig>(c);
  auto dma = std::make_unique<AxiDma>("dma", platform.services(), config,
                                      platform.port_bytes(config.port));
  platform.attach_master(dma->master.socket, config.port, "dma");
  return dma;
}

}  // namespace vp
