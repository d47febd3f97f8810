#include "fixed_latency_memory.h"

#include <cstring>

#include "payload_access.h"
#include "vp/bus/transaction_timing.h"

namespace vp {

FixedLatencyMemory::FixedLatencyMemory(sc_core::sc_module_name name, const DdrConfig& config,
                                       StatsRegistry& stats, const std::string& prefix,
                                       Tracer& tracer, Duration counter_window)
    : sc_module(name),
      socket("socket"),
      config_(config),
      clock_(std::string(this->name()) + ".clock", config.clock),
      storage_(config.size.bytes),
      bytes_per_clock_(config.width_bits / 8 * config.transfers_per_clock),
      bytes_(stats.counter(prefix + ".bytes")),
      reads_(stats.counter(prefix + ".reads")),
      writes_(stats.counter(prefix + ".writes")),
      busy_cycles_(stats.counter(prefix + ".busy_cycles")),
      errors_(stats.counter(prefix + ".errors")),
      wait_(stats.histogram(prefix + ".queue_wait_ns", 1e-3)),
      responses_("responses"),
      tracer_(tracer),
      track_(tracer.track(basename(), "data bus")),
      activity_(counter_window.ps, tracer.on(TraceCategory::Memory)) {
  activity_.attach(tracer, TraceCategory::Memory, track_, "ddr");
  socket.register_b_transport(this, &FixedLatencyMemory::b_transport);
  socket.register_nb_transport_fw(this, &FixedLatencyMemory::nb_transport_fw);
  socket.register_transport_dbg(this, &FixedLatencyMemory::transport_dbg);
  socket.register_get_direct_mem_ptr(this, &FixedLatencyMemory::get_direct_mem_ptr);

  const double peak =
      static_cast<double>(bytes_per_clock_) * static_cast<double>(config.clock.hz) / 1e6;
  stats.value(prefix + ".model", [] { return "fixed_latency"; });
  stats.value(prefix + ".peak_MBps", [peak] { return peak; });
  stats.value(prefix + ".transactions", [this] { return reads_.value() + writes_.value(); });
  stats.value(prefix + ".bandwidth_MBps", [this] {
    return megabytes_per_second(bytes_.value(), sc_core::sc_time_stamp().to_seconds());
  });
  stats.value(prefix + ".utilization", [this] {
    const double now = sc_core::sc_time_stamp().to_seconds();
    return now > 0 ? clock_.cycles(busy_cycles_.value()).to_seconds() / now : 0.0;
  });
  // Row buffers are not modelled by this model: the figure is null, not 0.
  stats.value(prefix + ".row_hit_rate", [] { return nullptr; });
  SC_HAS_PROCESS(FixedLatencyMemory);
  SC_THREAD(response_thread);
}

sc_core::sc_time FixedLatencyMemory::serve(tlm::tlm_generic_payload& gp,
                                           const sc_core::sc_time& delay) {
  if (!gp.is_read() && !gp.is_write()) {
    gp.set_response_status(tlm::TLM_OK_RESPONSE);  // IGNORE commands are allowed and do nothing
    return delay;
  }
  if (!apply_payload(storage_, gp)) {
    errors_.add();
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return delay;
  }
  const uint64_t length = gp.get_data_length();
  const uint64_t latency =
      gp.is_read() ? config_.read_latency_cycles : config_.write_latency_cycles;
  const uint64_t beats = (length + bytes_per_clock_ - 1) / bytes_per_clock_;

  const sc_core::sc_time arrival = sc_core::sc_time_stamp() + delay;
  const uint64_t accepted = clock_.edge_at_or_after(arrival);
  const uint64_t ready = accepted + latency;                    // data could start here
  const uint64_t start = std::max(ready, data_bus_free_edge_);  // ...and starts here
  const uint64_t end = start + beats;
  data_bus_free_edge_ = end;

  const sc_core::sc_time waited = clock_.edge(start) - clock_.edge(ready);
  TransactionTiming::add_wait(gp, waited);
  wait_.add(to_ps(waited));
  busy_cycles_.add(beats);
  bytes_.add(length);
  (gp.is_read() ? reads_ : writes_).add();
  activity_.add(to_ps(clock_.edge(start)), to_ps(clock_.edge(end)), length);
  gp.set_dmi_allowed(true);
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
  return clock_.edge(end) - sc_core::sc_time_stamp();
}

void FixedLatencyMemory::b_transport(int, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  delay = serve(gp, delay);
}

tlm::tlm_sync_enum FixedLatencyMemory::nb_transport_fw(int id, tlm::tlm_generic_payload& gp,
                                                       tlm::tlm_phase& phase,
                                                       sc_core::sc_time& delay) {
  if (phase == tlm::BEGIN_REQ) {
    // The request is taken at once; the response goes back at the end of the data.
    if (gp.has_mm()) gp.acquire();
    binding_of_[&gp] = id;
    responses_.notify(gp, serve(gp, delay));
    phase = tlm::END_REQ;
    return tlm::TLM_UPDATED;
  }
  if (phase == tlm::END_RESP) {
    end_resp_[id].notify(delay);
    return tlm::TLM_COMPLETED;
  }
  return tlm::TLM_ACCEPTED;
}

void FixedLatencyMemory::response_thread() {
  while (true) {
    wait(responses_.get_event());
    while (tlm::tlm_generic_payload* gp = responses_.get_next_transaction()) {
      const int id = binding_of_.at(gp);
      binding_of_.erase(gp);
      tlm::tlm_phase phase = tlm::BEGIN_RESP;
      sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
      if (socket[id]->nb_transport_bw(*gp, phase, delay) == tlm::TLM_ACCEPTED) wait(end_resp_[id]);
      if (gp->has_mm()) gp->release();
    }
  }
}

unsigned FixedLatencyMemory::transport_dbg(int, tlm::tlm_generic_payload& gp) {
  return debug_transport(storage_, gp);
}

bool FixedLatencyMemory::get_direct_mem_ptr(int, tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
  // Plain memory: the whole range, read and write. DMI accesses bypass the
  // data-bus model (no contention), at the unloaded latency.
  return grant_dmi(storage_, dmi, clock_.cycles(config_.read_latency_cycles + 1),
                   clock_.cycles(config_.write_latency_cycles + 1));
}

void FixedLatencyMemory::finish_trace(const sc_core::sc_time& end) {
  activity_.emit(to_ps(end));
}

}  // namespace vp
