// sc_spawn (a process per port and per channel) needs the dynamic-process API.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "interconnect.h"

#include <algorithm>

#include "transaction_timing.h"
#include "vp/kernel/report.h"

namespace vp {

struct Interconnect::Port {
  BusPortConfig config;
  ClockDomain clock;
  unsigned bytes;        // data width
  int ddr_port;          // index in platform.ddr.ports
  uint64_t ar_free = 0;  // first port-clock cycle each channel is free
  uint64_t w_free = 0;
  uint64_t r_free = 0;
  unsigned reads = 0, writes = 0;    // outstanding
  WaveSignal* reads_wave = nullptr;  // waves.vcd: the counts above
  WaveSignal* writes_wave = nullptr;
  std::deque<Transaction*> waiting_reads, waiting_writes;  // beyond the outstanding limit
  std::unique_ptr<PayloadEventQueue<tlm::tlm_generic_payload>> responses;
  InFlightMap<tlm::tlm_generic_payload, Transaction> finished;
  sc_core::sc_event end_resp;
  int binding = -1;
  Counter* read_bytes = nullptr;
  Counter* write_bytes = nullptr;
  uint64_t read_busy = 0, write_busy = 0;  // data-channel cycles
  WindowedActivity read_activity, write_activity;
  TraceTrack track;
  Port(const BusPortConfig& c, Duration window, bool recording)
      : config(c),
        clock(c.name + ".clock", c.clock),
        bytes(static_cast<unsigned>(c.width_bits / 8)),
        ddr_port(-1),
        read_activity(window.ps, recording),
        write_activity(window.ps, recording) {}
};

struct Interconnect::Channel {
  std::string name;
  std::vector<Piece*> pending;
  bool busy = false;                               // BEGIN_REQ sent, END_REQ not yet received
  tlm::tlm_generic_payload* in_request = nullptr;  // ...for this payload
  uint64_t next_grant = 0;                         // switch-clock cycle
  int last_port = -1;
  sc_core::sc_event wake;
  WindowedLevel depth;
  Channel(std::string n, Duration window, bool recording)
      : name(std::move(n)), depth(window.ps, recording) {}
};

Interconnect::Interconnect(sc_core::sc_module_name name, const BusConfig& bus, const DdrConfig& ddr,
                           StatsRegistry& stats, Tracer& tracer, Duration counter_window)
    : sc_module(name),
      target_socket("target_socket"),
      bus_(bus),
      ddr_base_(ddr.base),
      ddr_size_(ddr.size.bytes),
      switch_clock_(std::string(this->name()) + ".switch_clock", bus.clock),
      arrivals_("arrivals"),
      ready_pieces_("ready_pieces"),
      tracer_(tracer) {
  target_socket.register_nb_transport_fw(this, &Interconnect::nb_transport_fw);
  target_socket.register_b_transport(this, &Interconnect::b_transport);
  target_socket.register_transport_dbg(this, &Interconnect::transport_dbg);
  target_socket.register_get_direct_mem_ptr(this, &Interconnect::get_direct_mem_ptr);

  for (size_t i = 0; i < ddr.ports.size(); ++i) {
    for (int dir = 0; dir < 2; ++dir) {
      const std::string n = ddr.ports[i].name + (dir ? ".write" : ".read");
      auto s = std::make_unique<DdrSocket>(
          ("ddr_" + ddr.ports[i].name + (dir ? "_write" : "_read")).c_str());
      const int index = static_cast<int>(ddr_sockets.size());
      s->register_nb_transport_bw(this, &Interconnect::nb_transport_bw, index);
      s->register_invalidate_direct_mem_ptr(this, &Interconnect::invalidate_direct_mem_ptr, index);
      ddr_sockets.push_back(std::move(s));
      channels_.push_back(
          std::make_unique<Channel>(n, counter_window, tracer.on(TraceCategory::Bus)));
    }
  }
  for (size_t i = 0; i < bus.ports.size(); ++i) {
    auto port = std::make_unique<Port>(bus.ports[i], counter_window, tracer.on(TraceCategory::Bus));
    for (size_t d = 0; d < ddr.ports.size(); ++d) {
      if (ddr.ports[d].name == port->config.ddr_port) port->ddr_port = static_cast<int>(d);
    }
    port->responses = std::make_unique<PayloadEventQueue<tlm::tlm_generic_payload>>(
        ("responses_" + std::to_string(i)).c_str());
    const std::string p = "bus.ports." + port->config.name;
    port->read_bytes = &stats.counter(p + ".read_bytes");
    port->write_bytes = &stats.counter(p + ".write_bytes");
    Port* raw = port.get();
    // Busy data-channel time up to now: beats already reserved beyond the
    // end of the run do not count.
    auto utilization = [raw](uint64_t busy, uint64_t channel_free) {
      const sc_core::sc_time now = sc_core::sc_time_stamp();
      if (now == sc_core::SC_ZERO_TIME) return 0.0;
      const uint64_t at = raw->clock.edge_at_or_before(now);
      const uint64_t ahead = channel_free > at ? channel_free - at : 0;
      return raw->clock.cycles(busy > ahead ? busy - ahead : 0).to_seconds() / now.to_seconds();
    };
    stats.value(p + ".read_utilization",
                [raw, utilization] { return utilization(raw->read_busy, raw->r_free); });
    stats.value(p + ".write_utilization",
                [raw, utilization] { return utilization(raw->write_busy, raw->w_free); });
    // The busier of the two data channels: 1.0 means the port is saturated.
    stats.value(p + ".utilization", [raw, utilization] {
      return std::max(utilization(raw->read_busy, raw->r_free),
                      utilization(raw->write_busy, raw->w_free));
    });
    stats.value(p + ".bandwidth_MBps", [raw] {
      return megabytes_per_second(raw->read_bytes->value() + raw->write_bytes->value(),
                                  sc_core::sc_time_stamp().to_seconds());
    });
    port->track = tracer.track(basename(), port->config.name);
    port->read_activity.attach(tracer, TraceCategory::Bus, port->track,
                               port->config.name + " read");
    port->write_activity.attach(tracer, TraceCategory::Bus, port->track,
                                port->config.name + " write");
    ports_.push_back(std::move(port));
  }
  const TraceTrack switch_track = tracer.track(basename(), "switch");
  for (auto& c : channels_)
    c->depth.attach(tracer, TraceCategory::Bus, switch_track, "queue " + c->name, "bursts");

  SC_HAS_PROCESS(Interconnect);
  SC_THREAD(arrival_thread);
  SC_THREAD(piece_thread);
  for (size_t c = 0; c < channels_.size(); ++c) {
    sc_core::sc_spawn([this, c] { channel_thread(c); }, ("arbiter_" + std::to_string(c)).c_str());
  }
  for (size_t p = 0; p < ports_.size(); ++p) {
    sc_core::sc_spawn([this, p] { response_thread(static_cast<int>(p)); },
                      ("respond_" + ports_[p]->config.name).c_str());
  }
}

Interconnect::~Interconnect() = default;  // the pools free what is still in flight

void Interconnect::set_binding(int port, int binding) {
  if (port < 0)
    report_error(kMsgBus, std::string(name()) + ": attach to a port that does not exist");
  Port& p = *ports_.at(static_cast<size_t>(port));
  if (p.binding >= 0)
    report_error(kMsgBus,
                 std::string(name()) + ": port " + p.config.name + " already has a master");
  p.binding = binding;
}

Interconnect::Transaction* Interconnect::new_transaction() {
  return transaction_pool_.acquire();
}
void Interconnect::delete_transaction(Transaction* t) {
  transaction_pool_.release(t);
}
Interconnect::Piece* Interconnect::new_piece(const Piece& p) {
  Piece* piece = piece_record_pool_.acquire();
  *piece = p;
  return piece;
}
void Interconnect::delete_piece(Piece* p) {
  piece_record_pool_.release(p);
}

int Interconnect::port_index(const std::string& name) const {
  for (size_t i = 0; i < ports_.size(); ++i) {
    if (ports_[i]->config.name == name) return static_cast<int>(i);
  }
  return -1;
}
unsigned Interconnect::port_bytes(int port) const {
  return ports_.at(static_cast<size_t>(port))->bytes;
}

bool Interconnect::in_ddr(const tlm::tlm_generic_payload& gp) const {
  const uint64_t a = gp.get_address();
  return a >= ddr_base_ && a - ddr_base_ + gp.get_data_length() <= ddr_size_;
}

// --- from the masters ----------------------------------------------------------------------

tlm::tlm_sync_enum Interconnect::nb_transport_fw(int binding, tlm::tlm_generic_payload& gp,
                                                 tlm::tlm_phase& phase, sc_core::sc_time& delay) {
  const int port = port_of_binding_.at(static_cast<size_t>(binding));
  if (phase == tlm::BEGIN_REQ) {
    if (gp.has_mm()) gp.acquire();
    Transaction* t = new_transaction();
    t->gp = &gp;
    t->port = port;
    t->write = gp.is_write();
    arriving_.insert(&gp, t);
    arrivals_.notify(gp, delay);
    return tlm::TLM_ACCEPTED;
  }
  if (phase == tlm::END_RESP) {
    ports_[static_cast<size_t>(port)]->end_resp.notify(delay);
    return tlm::TLM_COMPLETED;
  }
  report_error(kMsgBus, std::string(name()) + ": port " +
                            ports_[static_cast<size_t>(port)]->config.name + ": unexpected phase " +
                            phase.get_name());
}

void Interconnect::b_transport(int binding, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  wait(delay);
  delay = sc_core::SC_ZERO_TIME;
  sc_core::sc_event done;
  Transaction* t = new_transaction();
  t->gp = &gp;
  t->port = port_of_binding_.at(static_cast<size_t>(binding));
  t->write = gp.is_write();
  t->done = &done;
  arriving_.insert(&gp, t);
  arrivals_.notify(gp);
  wait(done);
}

void Interconnect::arrival_thread() {
  while (true) {
    wait(arrivals_.get_event());
    while (tlm::tlm_generic_payload* gp = arrivals_.get_next_transaction()) {
      Transaction* t = arriving_.take(gp);
      t->arrival = sc_core::sc_time_stamp();
      request(t);
    }
  }
}

void Interconnect::request(Transaction* t) {
  Port& port = *ports_[static_cast<size_t>(t->port)];
  unsigned& out = t->write ? port.writes : port.reads;
  const uint64_t limit = t->write ? port.config.write_outstanding : port.config.read_outstanding;
  auto& waiting = t->write ? port.waiting_writes : port.waiting_reads;
  if (out >= limit || !waiting.empty()) {
    waiting.push_back(t);  // END_REQ waits for a completion
    return;
  }
  ++out;
  if (WaveSignal* w = t->write ? port.writes_wave : port.reads_wave) w->set(out);
  accept(t);
}

void Interconnect::accept(Transaction* t) {
  Port& port = *ports_[static_cast<size_t>(t->port)];
  tlm::tlm_generic_payload& gp = *t->gp;
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  const uint64_t edge = port.clock.edge_at_or_after(now);
  const unsigned length = gp.get_data_length();

  // Address (and, for writes, data) channel occupancy on the port.
  uint64_t accepted, data_in;
  if (t->write) {
    accepted = std::max(edge, port.w_free);
    const unsigned beats = data_beats(gp.get_address(), length, port.bytes);
    port.w_free = accepted + beats;
    port.write_busy += beats;
    port.write_bytes->add(length);
    port.write_activity.add(to_ps(port.clock.edge(accepted)),
                            to_ps(port.clock.edge(accepted + beats)), length);
    data_in = accepted + beats;
  } else {
    accepted = std::max(edge, port.ar_free);
    port.ar_free = accepted + 1;
    data_in = accepted + 1;
  }
  t->waited += port.clock.edge(accepted) - t->arrival;
  if (!t->done) {
    tlm::tlm_phase phase = tlm::END_REQ;
    sc_core::sc_time delay = port.clock.edge(accepted) - now;
    target_socket[port.binding]->nb_transport_bw(gp, phase, delay);
  }

  if (!in_ddr(gp) || port.ddr_port < 0) {
    // DECERR from the interconnect itself, after the port's latencies.
    t->error = true;
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    t->finished = port.clock.edge(data_in + port.config.request_latency_cycles +
                                  port.config.response_latency_cycles);
    t->pieces_left = 0;
    port.finished.insert(&gp, t);
    port.responses->notify(gp, t->finished - now);
    return;
  }

  const AxiExtension axi = axi_attributes(gp, port.bytes);
  std::vector<BurstPiece>& pieces = split_scratch_;
  split_incr_burst(gp.get_address(), length, port.bytes,
                   static_cast<unsigned>(bus_.max_burst_beats), pieces);
  t->pieces_left = static_cast<unsigned>(pieces.size());
  uint64_t beat = accepted;
  for (const BurstPiece& bp : pieces) {
    tlm::tlm_generic_payload* child = allocate_piece();
    child->set_command(gp.get_command());
    child->set_address(bp.address - ddr_base_);
    const uint64_t offset = bp.address - gp.get_address();
    child->set_data_ptr(gp.get_data_ptr() + offset);
    child->set_data_length(bp.bytes);
    child->set_streaming_width(bp.bytes);
    if (gp.get_byte_enable_ptr() && gp.get_byte_enable_length() >= length) {
      child->set_byte_enable_ptr(gp.get_byte_enable_ptr() + offset);
      child->set_byte_enable_length(bp.bytes);
    } else {
      child->set_byte_enable_ptr(gp.get_byte_enable_ptr());
      child->set_byte_enable_length(gp.get_byte_enable_length());
    }
    child->set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    child->set_dmi_allowed(false);
    AxiExtension* cax = child->get_extension<AxiExtension>();
    *cax = axi;
    cax->len = static_cast<uint16_t>(data_beats(bp.address, bp.bytes, port.bytes) - 1);
    child->get_extension<TransactionTiming>()->wait = sc_core::SC_ZERO_TIME;
    // A write burst moves on once its own data is in; reads once the address is.
    const uint64_t in = t->write ? beat + data_beats(bp.address, bp.bytes, port.bytes) : data_in;
    beat = in;
    Piece* piece =
        new_piece(Piece{t, child, port.clock.edge(in + port.config.request_latency_cycles),
                        next_sequence_++, axi.qos});
    pieces_.insert(child, piece);
    child->acquire();
    ready_pieces_.notify(*child, piece->ready - now);
  }
}

// --- the switch ----------------------------------------------------------------------------

void Interconnect::piece_thread() {
  while (true) {
    wait(ready_pieces_.get_event());
    while (tlm::tlm_generic_payload* gp = ready_pieces_.get_next_transaction()) {
      Piece* piece = pieces_.at(gp);
      const Port& port = *ports_[static_cast<size_t>(piece->parent->port)];
      Channel& c =
          *channels_[static_cast<size_t>(2 * port.ddr_port + (piece->parent->write ? 1 : 0))];
      c.pending.push_back(piece);
      c.depth.set(to_ps(sc_core::sc_time_stamp()), static_cast<double>(c.pending.size()));
      c.wake.notify(sc_core::SC_ZERO_TIME);
    }
  }
}

size_t Interconnect::pick(Channel& c) {
  // Candidates in round-robin order of their ports, starting after the last winner.
  const int n = static_cast<int>(ports_.size());
  auto rr_distance = [&](const Piece* p) { return (p->parent->port - c.last_port - 1 + n) % n; };
  size_t best = 0;
  for (size_t i = 1; i < c.pending.size(); ++i) {
    const Piece* a = c.pending[i];
    const Piece* b = c.pending[best];
    bool better;
    if (bus_.arbitration == "qos" && a->qos != b->qos) {
      better = a->qos > b->qos;
    } else if (bus_.arbitration == "fixed_priority" &&
               ports_[static_cast<size_t>(a->parent->port)]->config.priority !=
                   ports_[static_cast<size_t>(b->parent->port)]->config.priority) {
      better = ports_[static_cast<size_t>(a->parent->port)]->config.priority >
               ports_[static_cast<size_t>(b->parent->port)]->config.priority;
    } else if (rr_distance(a) != rr_distance(b)) {
      better = rr_distance(a) < rr_distance(b);
    } else {
      better = a->sequence < b->sequence;  // same port: in order
    }
    if (better) best = i;
  }
  return best;
}

void Interconnect::channel_thread(size_t index) {
  Channel& c = *channels_[index];
  while (true) {
    if (c.pending.empty() || c.busy) {
      wait(c.wake);
      continue;
    }
    const uint64_t cycle =
        std::max(switch_clock_.edge_at_or_after(sc_core::sc_time_stamp()), c.next_grant);
    const sc_core::sc_time at = switch_clock_.edge(cycle);
    if (at > sc_core::sc_time_stamp()) {
      wait(at - sc_core::sc_time_stamp());
      continue;  // more may have arrived meanwhile
    }
    const size_t i = pick(c);
    Piece* piece = c.pending[i];
    c.pending.erase(c.pending.begin() + static_cast<std::ptrdiff_t>(i));
    c.depth.set(to_ps(at), static_cast<double>(c.pending.size()));
    c.last_port = piece->parent->port;
    c.next_grant = cycle + 1;
    piece->parent->waited += at - piece->ready;

    c.busy = true;
    c.in_request = piece->gp;
    tlm::tlm_phase phase = tlm::BEGIN_REQ;
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    const tlm::tlm_sync_enum status =
        (*ddr_sockets[index])->nb_transport_fw(*piece->gp, phase, delay);
    if (status != tlm::TLM_ACCEPTED) {
      c.busy = false;
      c.in_request = nullptr;
      if (status == tlm::TLM_UPDATED && phase == tlm::BEGIN_RESP) {
        // The response came on the return path: the initiator ends it with
        // END_RESP on the forward path (IEEE 1666-2011 15.2.4) before the
        // piece goes back to the pool.
        tlm::tlm_phase end = tlm::END_RESP;
        sc_core::sc_time end_delay = delay;
        (*ddr_sockets[index])->nb_transport_fw(*piece->gp, end, end_delay);
      }
      if (phase == tlm::BEGIN_RESP || status == tlm::TLM_COMPLETED)
        piece_done(piece, sc_core::sc_time_stamp() + delay);
    }
  }
}

tlm::tlm_sync_enum Interconnect::nb_transport_bw(int socket, tlm::tlm_generic_payload& gp,
                                                 tlm::tlm_phase& phase, sc_core::sc_time& delay) {
  Channel& c = *channels_[static_cast<size_t>(socket)];
  // The DDR port takes the next burst: the arbiter is woken only if one
  // waits (with none, the next arrival wakes it).
  auto request_ended = [&c, &delay] {
    c.busy = false;
    c.in_request = nullptr;
    if (!c.pending.empty()) c.wake.notify(delay);
  };
  if (phase == tlm::END_REQ) {
    request_ended();
    return tlm::TLM_ACCEPTED;
  }
  if (phase == tlm::BEGIN_RESP) {
    // BEGIN_RESP implies END_REQ, for this request only.
    if (c.busy && c.in_request == &gp) request_ended();
    piece_done(pieces_.at(&gp), sc_core::sc_time_stamp() + delay);
    return tlm::TLM_COMPLETED;
  }
  report_error(kMsgBus,
               std::string(name()) + ": unexpected phase " + phase.get_name() + " from the DDR");
}

void Interconnect::piece_done(Piece* piece, const sc_core::sc_time& at) {
  Transaction* t = piece->parent;
  Port& port = *ports_[static_cast<size_t>(t->port)];
  tlm::tlm_generic_payload& gp = *piece->gp;
  const uint64_t back = port.clock.edge_at_or_after(at) + port.config.response_latency_cycles;
  sc_core::sc_time finished;
  if (t->write) {
    finished = port.clock.edge(back);  // write response: one beat on the B channel
  } else {
    // Store and forward: the read-data channel carries the burst once it is here.
    const unsigned beats = data_beats(gp.get_address(), gp.get_data_length(), port.bytes);
    const uint64_t start = std::max(back, port.r_free);
    port.r_free = start + beats;
    port.read_busy += beats;
    port.read_bytes->add(gp.get_data_length());
    port.read_activity.add(to_ps(port.clock.edge(start)), to_ps(port.clock.edge(start + beats)),
                           gp.get_data_length());
    t->waited += port.clock.edge(start) - port.clock.edge(back);
    finished = port.clock.edge(start + beats);
  }
  t->waited += gp.get_extension<TransactionTiming>()->wait;
  if (gp.is_response_error()) {
    t->error = true;
    t->gp->set_response_status(gp.get_response_status());
  }
  t->finished = std::max(t->finished, finished);
  pieces_.take(&gp);
  delete_piece(piece);
  gp.release();
  if (--t->pieces_left == 0) {
    if (!t->error) t->gp->set_response_status(tlm::TLM_OK_RESPONSE);
    port.finished.insert(t->gp, t);
    port.responses->notify(*t->gp, t->finished - sc_core::sc_time_stamp());
  }
}

// --- back to the masters -------------------------------------------------------------------

void Interconnect::response_thread(int index) {
  Port& port = *ports_[static_cast<size_t>(index)];
  while (true) {
    wait(port.responses->get_event());
    while (tlm::tlm_generic_payload* gp = port.responses->get_next_transaction()) {
      Transaction* t = port.finished.take(gp);
      transaction_done(t);
      if (t->done) {
        t->done->notify();
        delete_transaction(t);
        continue;
      }
      delete_transaction(t);
      tlm::tlm_phase phase = tlm::BEGIN_RESP;
      sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
      const tlm::tlm_sync_enum status =
          target_socket[port.binding]->nb_transport_bw(*gp, phase, delay);
      if (status == tlm::TLM_ACCEPTED) wait(port.end_resp);  // response exclusion
      if (gp->has_mm()) gp->release();
    }
  }
}

void Interconnect::transaction_done(Transaction* t) {
  Port& port = *ports_[static_cast<size_t>(t->port)];
  if (on_response) on_response(t->port, *t->gp);
  TransactionTiming::add_wait(*t->gp, t->waited);
  unsigned& out = t->write ? port.writes : port.reads;
  --out;
  auto& waiting = t->write ? port.waiting_writes : port.waiting_reads;
  if (!waiting.empty()) {
    Transaction* next = waiting.front();
    waiting.pop_front();
    ++out;
    accept(next);
  }
  if (WaveSignal* w = t->write ? port.writes_wave : port.reads_wave) w->set(out);
}

void Interconnect::attach_waves(Waves& waves) {
  for (const auto& p : ports_) {
    p->reads_wave = waves.signal("bus." + p->config.name + ".reads_outstanding", 8);
    p->writes_wave = waves.signal("bus." + p->config.name + ".writes_outstanding", 8);
  }
}

// --- pieces, debug, DMI --------------------------------------------------------------------

tlm::tlm_generic_payload* Interconnect::allocate_piece() {
  if (piece_free_.empty()) {
    auto gp = std::make_unique<tlm::tlm_generic_payload>(this);
    gp->set_extension(new AxiExtension);  // owned by the payload
    gp->set_extension(new TransactionTiming);
    piece_free_.push_back(gp.get());
    piece_pool_.push_back(std::move(gp));
  }
  tlm::tlm_generic_payload* gp = piece_free_.back();
  piece_free_.pop_back();
  return gp;
}

void Interconnect::free(tlm::tlm_generic_payload* gp) {
  piece_free_.push_back(gp);
}

unsigned Interconnect::transport_dbg(int, tlm::tlm_generic_payload& gp) {
  if (!in_ddr(gp) || ddr_sockets.empty()) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  const uint64_t address = gp.get_address();
  gp.set_address(address - ddr_base_);
  const unsigned n = (*ddr_sockets[0])->transport_dbg(gp);
  gp.set_address(address);
  return n;
}

bool Interconnect::get_direct_mem_ptr(int, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
  const uint64_t address = gp.get_address();
  if (address < ddr_base_ || address - ddr_base_ >= ddr_size_ || ddr_sockets.empty()) return false;
  gp.set_address(address - ddr_base_);
  const bool granted = (*ddr_sockets[0])->get_direct_mem_ptr(gp, dmi);
  gp.set_address(address);
  dmi.set_start_address(dmi.get_start_address() + ddr_base_);
  dmi.set_end_address(dmi.get_end_address() + ddr_base_);
  return granted;
}

void Interconnect::invalidate_direct_mem_ptr(int, sc_dt::uint64 start, sc_dt::uint64 end) {
  for (unsigned i = 0; i < target_socket.size(); ++i) {
    target_socket[i]->invalidate_direct_mem_ptr(start + ddr_base_, end + ddr_base_);
  }
}

void Interconnect::finish(const sc_core::sc_time& end) {
  for (auto& p : ports_) {
    p->read_activity.emit(to_ps(end));
    p->write_activity.emit(to_ps(end));
  }
  for (auto& c : channels_) c->depth.emit(to_ps(end));
}

}  // namespace vp
