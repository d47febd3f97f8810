// sc_spawn (one response process per port) needs the dynamic-process API.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "ddr3_controller.h"

#include <cstring>

#include "payload_access.h"
#include "vp/bus/axi.h"
#include "vp/bus/transaction_timing.h"
#include "vp/kernel/report.h"

namespace vp {

namespace {
// Row segments of an access: pieces that stay within one DRAM row, in order.
struct Segment {
  uint64_t offset;
  uint64_t bytes;
};
template <class Visit>
void for_each_row_segment(const Ddr3Params& p, uint64_t offset, uint64_t bytes, Visit&& visit) {
  const uint64_t row = p.row_bytes();
  for (uint64_t at = offset, end = offset + bytes; at < end;) {
    const uint64_t next = std::min(end, (at / row + 1) * row);
    visit(Segment{at, next - at});
    at = next;
  }
}
}  // namespace

Ddr3Controller::Ddr3Controller(sc_core::sc_module_name name, const DdrConfig& config,
                               StatsRegistry& stats, Tracer& tracer, Duration counter_window)
    : sc_module(name),
      socket("socket"),
      config_(config),
      clock_(std::string(this->name()) + ".clock", config.clock),
      storage_(config.size.bytes),
      device_([&] {
        Ddr3Params p = config.timing;
        p.bus_bytes = config.width_bits / 8;
        return p;
      }()),
      arrivals_("arrivals"),
      releases_("releases"),
      bytes_(stats.counter("ddr.bytes")),
      reads_(stats.counter("ddr.reads")),
      writes_(stats.counter("ddr.writes")),
      row_hits_(stats.counter("ddr.row_hits")),
      row_misses_(stats.counter("ddr.row_misses")),
      row_closed_(stats.counter("ddr.row_closed")),
      tracer_(tracer),
      track_(tracer.track(basename(), "data bus")),
      activity_(counter_window.ps, tracer.on(TraceCategory::Memory)),
      queue_level_(counter_window.ps, tracer.on(TraceCategory::Memory)) {
  activity_.attach(tracer, TraceCategory::Memory, track_, "ddr");
  queue_level_.attach(tracer, TraceCategory::Memory, track_, "ddr queue depth", "requests");
  socket.register_nb_transport_fw(this, &Ddr3Controller::nb_transport_fw);
  socket.register_b_transport(this, &Ddr3Controller::b_transport);
  socket.register_transport_dbg(this, &Ddr3Controller::transport_dbg);
  socket.register_get_direct_mem_ptr(this, &Ddr3Controller::get_direct_mem_ptr);

  // Each configured port has a read queue (binding 2i) and a write queue (2i + 1).
  for (size_t i = 0; i < 2 * config.ports.size(); ++i) {
    ports_.push_back(std::make_unique<Port>());
    Port& port = *ports_[i];
    port.index = static_cast<int>(i);
    port.config = config.ports[i / 2];
    port.config.name += i % 2 ? ".write" : ".read";
    const std::string id = config.ports[i / 2].name + (i % 2 ? "_write" : "_read");
    port.responses =
        std::make_unique<PayloadEventQueue<tlm::tlm_generic_payload>>(("responses_" + id).c_str());
    const std::string p = "ddr.ports." + port.config.name;
    port.bytes = &stats.counter(p + ".bytes");
    port.transactions = &stats.counter(p + ".transactions");
    port.queue_wait = &stats.histogram(p + ".queue_wait_ns", 1e-3);
    sc_core::sc_spawn_options opts;
    sc_core::sc_spawn([this, i] { response_thread(static_cast<int>(i)); },
                      ("respond_" + id).c_str(), &opts);
  }

  const double peak = static_cast<double>(config.width_bits / 8 * config.transfers_per_clock) *
                      static_cast<double>(config.clock.hz) / 1e6;
  stats.value("ddr.model", [] { return "ddr3"; });
  stats.value("ddr.peak_MBps", [peak] { return peak; });
  stats.value("ddr.transactions", [this] { return reads_.value() + writes_.value(); });
  stats.value("ddr.bandwidth_MBps", [this] {
    return megabytes_per_second(bytes_.value(), sc_core::sc_time_stamp().to_seconds());
  });
  stats.value("ddr.utilization", [this] {
    const double now = sc_core::sc_time_stamp().to_seconds();
    return now > 0 ? clock_.cycles(device_.data_busy_clocks()).to_seconds() / now : 0.0;
  });
  stats.value("ddr.row_hit_rate", [this]() -> nlohmann::json {
    const uint64_t all = row_hits_.value() + row_misses_.value() + row_closed_.value();
    if (all == 0) return nullptr;
    return static_cast<double>(row_hits_.value()) / static_cast<double>(all);
  });
  stats.value("ddr.refreshes", [this] { return device_.refreshes(); });

  arbiter_sleep_ |= arbiter_wake_;
  arbiter_sleep_ |= space_freed_;
  SC_HAS_PROCESS(Ddr3Controller);
  SC_THREAD(arrival_thread);
  SC_THREAD(arbiter_thread);
  SC_THREAD(scheduler_thread);
  SC_THREAD(release_thread);
}

Ddr3Controller::~Ddr3Controller() = default;

void Ddr3Controller::wait_until_cycle(uint64_t cycle) {
  const sc_core::sc_time t = clock_.edge(cycle);
  if (t > sc_core::sc_time_stamp()) wait(t - sc_core::sc_time_stamp());
}

// --- transport -----------------------------------------------------------------------------

tlm::tlm_sync_enum Ddr3Controller::nb_transport_fw(int port, tlm::tlm_generic_payload& gp,
                                                   tlm::tlm_phase& phase, sc_core::sc_time& delay) {
  if (phase == tlm::BEGIN_REQ) {
    if (gp.has_mm()) gp.acquire();
    arriving_.insert(&gp, ports_.at(static_cast<size_t>(port)).get());
    arrivals_.notify(gp, delay);
    return tlm::TLM_ACCEPTED;
  }
  if (phase == tlm::END_RESP) {
    ports_.at(static_cast<size_t>(port))->end_resp.notify(delay);
    return tlm::TLM_COMPLETED;
  }
  report_error(kMsgMemory, std::string(name()) + ": unexpected phase " +
                               std::string(phase.get_name()) + " on port " + std::to_string(port));
}

void Ddr3Controller::b_transport(int port, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  // An LT initiator: synchronise, queue like any request, wait for the response.
  wait(delay);
  delay = sc_core::SC_ZERO_TIME;
  sc_core::sc_event done;
  arriving_.insert(&gp, ports_.at(static_cast<size_t>(port)).get());
  blocking_done_.insert(&gp, &done);
  arrivals_.notify(gp);
  wait(done);
}

void Ddr3Controller::arrival_thread() {
  while (true) {
    wait(arrivals_.get_event());
    while (tlm::tlm_generic_payload* gp = arrivals_.get_next_transaction()) {
      Request r{gp, arriving_.take(gp)->index, next_sequence_++, sc_core::sc_time_stamp(), nullptr};
      if (blocking_done_.size() > 0 && blocking_done_.contains(gp))
        r.done = blocking_done_.take(gp);
      admit(r);
    }
  }
}

void Ddr3Controller::admit(Request r) {
  Port& port = *ports_.at(static_cast<size_t>(r.port));
  if (port.queue.size() < port.config.queue_depth && port.waiting.empty()) {
    enqueue(r);
  } else {
    port.waiting.push_back(r);  // END_REQ is held back: the initiator may not send more
  }
}

void Ddr3Controller::enqueue(const Request& r) {
  ports_.at(static_cast<size_t>(r.port))->queue.push_back(r);
  if (!r.done) {
    tlm::tlm_phase phase = tlm::END_REQ;
    sc_core::sc_time zero = sc_core::SC_ZERO_TIME;
    socket[r.port]->nb_transport_bw(*r.gp, phase, zero);
  }
  arbiter_wake_.notify(sc_core::SC_ZERO_TIME);
}

// --- port arbitration ----------------------------------------------------------------------

int Ddr3Controller::pick_port() {
  const int n = static_cast<int>(ports_.size());
  int best = -1;
  for (int k = 1; k <= n; ++k) {
    const int i = (last_port_ + k) % n;  // round-robin order starting after the last winner
    if (ports_[static_cast<size_t>(i)]->queue.empty()) continue;
    if (config_.port_arbitration == "round_robin") return i;
    if (best < 0 || ports_[static_cast<size_t>(i)]->config.priority >
                        ports_[static_cast<size_t>(best)]->config.priority) {
      best = i;
    }
  }
  return best;
}

void Ddr3Controller::arbiter_thread() {
  while (true) {
    const int p = queue_.size() + in_banks_ < config_.queue_depth ? pick_port() : -1;
    if (p < 0) {
      wait(arbiter_sleep_);
      continue;
    }
    // One transfer per DDR clock, on a clock edge.
    wait_until_cycle(clock_.edge_at_or_after(sc_core::sc_time_stamp()));
    Port& port = *ports_[static_cast<size_t>(p)];
    queue_.push_back(port.queue.front());
    port.queue.pop_front();
    last_port_ = p;
    set_queue_level();
    // Requests held back while the port queue was full enter it in order.
    while (!port.waiting.empty() && port.queue.size() < port.config.queue_depth) {
      Request next = port.waiting.front();
      port.waiting.pop_front();
      enqueue(next);
    }
    scheduler_wake_.notify(sc_core::SC_ZERO_TIME);
    wait(clock_.edge(clock_.edge_at_or_after(sc_core::sc_time_stamp()) + 1) -
         sc_core::sc_time_stamp());
  }
}

bool Ddr3Controller::any_port_queued() const {
  for (const auto& port : ports_)
    if (!port->queue.empty()) return true;
  return false;
}

// --- scheduling ----------------------------------------------------------------------------

unsigned Ddr3Controller::qos_of(const Request& r) {
  const auto* axi = r.gp->get_extension<AxiExtension>();
  return axi ? axi->qos : 0;
}

bool Ddr3Controller::conflicts_with_older(size_t index) const {
  const auto& r = *queue_[index].gp;
  const uint64_t lo = r.get_address(), hi = lo + r.get_data_length();
  for (size_t i = 0; i < index; ++i) {
    const auto& o = *queue_[i].gp;
    if (!r.is_write() && !o.is_write()) continue;  // reads may pass reads
    if (o.get_address() < hi && lo < o.get_address() + o.get_data_length()) return true;
  }
  return false;
}

unsigned Ddr3Controller::qos_level() const {
  // With qos_first only the highest AxQOS present competes.
  unsigned level = 0;
  if (config_.qos_first)
    for (const Request& r : queue_) level = std::max(level, qos_of(r));
  return level;
}

bool Ddr3Controller::eligible(size_t i, unsigned level) const {
  return (!config_.qos_first || qos_of(queue_[i]) == level) && !conflicts_with_older(i);
}

size_t Ddr3Controller::pick_request() {
  // The queue is in arrival order at the controller: index 0 is the oldest.
  const unsigned level = qos_level();
  if (config_.scheduler == "fr_fcfs_in_order") {
    for (size_t i = 0; i < queue_.size(); ++i) {
      if (!eligible(i, level)) continue;
      const Ddr3Location where = ddr3_map(device_.params(), queue_[i].gp->get_address());
      if (device_.is_row_hit(where)) return i;
    }
  }
  for (size_t i = 0; i < queue_.size(); ++i) {
    if (eligible(i, level)) return i;
  }
  return 0;  // the oldest always may go
}

long Ddr3Controller::pick_ready(uint64_t cycle, uint64_t* next) const {
  const unsigned level = qos_level();
  long oldest_ready = -1;
  *next = UINT64_MAX;
  for (size_t i = 0; i < queue_.size(); ++i) {
    if (!eligible(i, level)) continue;
    const tlm::tlm_generic_payload& gp = *queue_[i].gp;
    const Ddr3Location where = ddr3_map(device_.params(), gp.get_address());
    const uint64_t ready = device_.first_command_ready(where, gp.is_write());
    if (ready > cycle) {
      *next = std::min(*next, ready);
      continue;
    }
    if (device_.is_row_hit(where)) return static_cast<long>(i);  // the oldest ready row hit
    if (oldest_ready < 0) oldest_ready = static_cast<long>(i);
  }
  // No hit can take its column command now: the oldest request whose bank
  // can take its PRE or ACT (an older one waiting for tRAS or tRP does not
  // hold back the other banks).
  return oldest_ready;
}

void Ddr3Controller::execute(const Request& r, uint64_t now, uint64_t* first_command,
                             uint64_t* last_cas, uint64_t* data_end) {
  tlm::tlm_generic_payload& gp = *r.gp;
  const uint64_t offset = gp.get_address();
  const unsigned length = gp.get_data_length();
  if (!storage_.contains(offset, length)) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    *first_command = *last_cas = *data_end = now;
    return;
  }
  // Functional access in scheduling order (hazards kept in order by conflicts_with_older).
  apply_payload(storage_, gp);
  gp.set_response_status(tlm::TLM_OK_RESPONSE);

  const Ddr3Params& p = device_.params();
  bool first = true;
  for_each_row_segment(p, offset, length, [&](const Segment& s) {
    const uint64_t bursts =
        (s.offset + s.bytes - 1) / p.burst_bytes() - s.offset / p.burst_bytes() + 1;
    const Ddr3Schedule d = device_.access(now, ddr3_map(p, s.offset), bursts, gp.is_write());
    switch (d.kind) {
      case Ddr3Schedule::Kind::Hit:
        row_hits_.add();
        break;
      case Ddr3Schedule::Kind::Miss:
        row_misses_.add();
        break;
      case Ddr3Schedule::Kind::Closed:
        row_closed_.add();
        break;
    }
    const uint64_t cmd = d.kind == Ddr3Schedule::Kind::Hit    ? d.first_cas
                         : d.kind == Ddr3Schedule::Kind::Miss ? d.precharge
                                                              : d.activate;
    if (first) *first_command = cmd;
    first = false;
    *last_cas = d.last_cas;
    *data_end = d.data_end;
    activity_.add(to_ps(clock_.edge(d.data_start)), to_ps(clock_.edge(d.data_end)), s.bytes);
  });
}

void Ddr3Controller::scheduler_thread() {
  const bool bank_parallel = config_.scheduler == "fr_fcfs";
  while (true) {
    if (queue_.empty()) {
      wait(scheduler_wake_);
      continue;
    }
    const uint64_t now = clock_.edge_at_or_after(sc_core::sc_time_stamp());
    wait_until_cycle(now);
    size_t index = 0;
    if (bank_parallel) {
      uint64_t next = 0;
      const long ready = pick_ready(now, &next);
      if (ready < 0) {
        // Nothing can take a command this clock: wait for the first that can, or a new request.
        const uint64_t at = next == UINT64_MAX ? now + 1 : std::max(next, now + 1);
        wait(clock_.edge(at) - sc_core::sc_time_stamp(), scheduler_wake_);
        continue;
      }
      index = static_cast<size_t>(ready);
    } else {
      index = pick_request();
    }
    const Request r = queue_[index];
    queue_.erase(queue_.begin() + static_cast<std::ptrdiff_t>(index));
    ++in_banks_;

    uint64_t first_command = now, last_cas = now, data_end = now;
    execute(r, now, &first_command, &last_cas, &data_end);
    const sc_core::sc_time queued = clock_.edge(first_command) - r.arrival;
    TransactionTiming::add_wait(*r.gp, queued);
    Port& port = *ports_[static_cast<size_t>(r.port)];
    port.queue_wait->add(to_ps(queued));
    if (r.gp->is_response_ok()) {
      port.bytes->add(r.gp->get_data_length());
      port.transactions->add();
      bytes_.add(r.gp->get_data_length());
      (r.gp->is_read() ? reads_ : writes_).add();
    }
    // The entry is free at the last column command; the response follows the data.
    releases_.notify(*r.gp, clock_.edge(last_cas) - sc_core::sc_time_stamp());
    if (r.done) {
      r.done->notify(clock_.edge(data_end) - sc_core::sc_time_stamp());
    } else {
      port.responses->notify(*r.gp, clock_.edge(data_end) - sc_core::sc_time_stamp());
    }
    // One decision per clock. In order, the next request waits until one
    // clock after this one's first command; bank-parallel, the next clock.
    wait_until_cycle(bank_parallel ? now + 1 : std::max(now, first_command) + 1);
  }
}

void Ddr3Controller::release_thread() {
  while (true) {
    wait(releases_.get_event());
    while (releases_.get_next_transaction()) {
      --in_banks_;
      set_queue_level();
      // Only a port arbiter with requests to move has a use for the space.
      if (any_port_queued()) space_freed_.notify(sc_core::SC_ZERO_TIME);
    }
  }
}

void Ddr3Controller::set_queue_level() {
  queue_level_.set(to_ps(sc_core::sc_time_stamp()), static_cast<double>(queue_.size() + in_banks_));
}

void Ddr3Controller::response_thread(int index) {
  Port& port = *ports_[static_cast<size_t>(index)];
  while (true) {
    wait(port.responses->get_event());
    while (tlm::tlm_generic_payload* gp = port.responses->get_next_transaction()) {
      tlm::tlm_phase phase = tlm::BEGIN_RESP;
      sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
      const tlm::tlm_sync_enum status = socket[index]->nb_transport_bw(*gp, phase, delay);
      // Response exclusion: the next BEGIN_RESP on this port waits for END_RESP.
      if (status == tlm::TLM_ACCEPTED)
        wait(port.end_resp);
      else if (status == tlm::TLM_UPDATED && phase == tlm::END_RESP &&
               delay > sc_core::SC_ZERO_TIME)
        wait(delay);
      if (gp->has_mm()) gp->release();
    }
  }
}

// --- direct access -------------------------------------------------------------------------

unsigned Ddr3Controller::transport_dbg(int, tlm::tlm_generic_payload& gp) {
  return debug_transport(storage_, gp);
}

bool Ddr3Controller::get_direct_mem_ptr(int, tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
  // DMI bypasses the controller's queues and the DRAM timing: the unloaded
  // row-hit read latency is what DMI users are told.
  return grant_dmi(storage_, dmi,
                   clock_.cycles(device_.params().cl + device_.params().burst_clocks()),
                   clock_.cycles(device_.params().cwl + device_.params().burst_clocks()));
}

void Ddr3Controller::finish(const sc_core::sc_time& end) {
  device_.refresh_until(clock_.edge_at_or_before(end));
  activity_.emit(to_ps(end));
  queue_level_.emit(to_ps(end));
}

}  // namespace vp
