#include "traffic_generator.h"

#include <cmath>

#include "vp/kernel/clock.h"
#include "vp/kernel/report.h"

namespace vp {

TrafficGenerator::TrafficGenerator(sc_core::sc_module_name name, const TrafficConfig& config,
                                   uint64_t seed, StatsRegistry& stats, Tracer& tracer,
                                   unsigned bus_bytes)
    : sc_module(name),
      socket("socket"),
      config_(config),
      bus_bytes_(bus_bytes),
      address_random_(seed, config.name + "/address"),
      command_random_(seed, config.name + "/command"),
      master_stats_(stats, config.name),
      tracer_(tracer) {
  socket.register_nb_transport_bw(this, &TrafficGenerator::nb_transport_bw);
  const uint64_t burst = config_.burst_bytes.bytes;
  const uint64_t step = config_.pattern == "strided" ? config_.stride.bytes : burst;
  // Offsets 0, step, 2*step, ... whose whole burst fits in the region.
  positions_ = (config_.size.bytes - burst) / step + 1;
  slot_busy_.assign(config_.outstanding, false);
  for (uint64_t i = 0; i < config_.outstanding; ++i) {
    const std::string track = i == 0 ? config.name : config.name + " [" + std::to_string(i) + "]";
    slot_tracks_.push_back(tracer.track("traffic", track));
  }

  SC_HAS_PROCESS(TrafficGenerator);
  SC_THREAD(run);
}

TrafficGenerator::~TrafficGenerator() = default;

uint64_t TrafficGenerator::address_of(uint64_t k) {
  const uint64_t burst = config_.burst_bytes.bytes;
  if (config_.pattern == "random") return config_.base + address_random_.below(positions_) * burst;
  const uint64_t step = config_.pattern == "strided" ? config_.stride.bytes : burst;
  return config_.base + (k % positions_) * step;
}

sc_core::sc_time TrafficGenerator::apply_on_off(sc_core::sc_time t) const {
  if (config_.on.ps == 0 || config_.off.ps == 0) return t;
  // Periods of on + off from start; a time in an off part moves to the next on part.
  const uint64_t start = config_.start.ps, period = config_.on.ps + config_.off.ps;
  const uint64_t ps = to_ps(t);
  if (ps < start) return t;
  const uint64_t into = (ps - start) % period;
  return into < config_.on.ps ? t : ps_time(ps + (period - into));
}

sc_core::sc_time TrafficGenerator::scheduled_time(uint64_t k) const {
  const uint64_t start = config_.start.ps;
  if (config_.bandwidth_MBps <= 0) return ps_time(start);
  // k * bytes / (MBps * 10^6 B/s) in ps = k * bytes * 10^6 / MBps.
  const long double ps = static_cast<long double>(k) *
                         static_cast<long double>(config_.burst_bytes.bytes) * 1e6L /
                         static_cast<long double>(config_.bandwidth_MBps);
  return ps_time(start + static_cast<uint64_t>(std::llround(ps)));
}

tlm::tlm_generic_payload* TrafficGenerator::allocate() {
  if (free_list_.empty()) {
    auto gp = std::make_unique<tlm::tlm_generic_payload>(this);
    buffers_.push_back(std::make_unique<uint8_t[]>(config_.burst_bytes.bytes));
    gp->set_data_ptr(buffers_.back().get());
    // Owned by the payload from here on: it frees its extensions when destroyed.
    gp->set_extension(new AxiExtension);
    gp->set_extension(new TransactionTiming);
    free_list_.push_back(gp.get());
    pool_.push_back(std::move(gp));
  }
  tlm::tlm_generic_payload* gp = free_list_.back();
  free_list_.pop_back();
  return gp;
}

void TrafficGenerator::free(tlm::tlm_generic_payload* gp) {
  free_list_.push_back(gp);
}

void TrafficGenerator::run() {
  const sc_core::sc_time stop = config_.stop.ps ? ps_time(config_.stop.ps) : sc_core::SC_ZERO_TIME;
  const unsigned length = static_cast<unsigned>(config_.burst_bytes.bytes);
  for (uint64_t k = 0;; ++k) {
    // Wait for the due time, an on period, a free slot and the previous END_REQ.
    while (true) {
      const sc_core::sc_time due =
          apply_on_off(std::max(scheduled_time(k), sc_core::sc_time_stamp()));
      if (due > sc_core::sc_time_stamp()) wait(due - sc_core::sc_time_stamp());
      if (in_flight_.size() >= config_.outstanding) {
        wait(response_);
        continue;
      }
      if (pending_request_) {
        wait(end_req_);
        continue;
      }
      if (request_free_at_ > sc_core::sc_time_stamp()) {
        wait(request_free_at_ - sc_core::sc_time_stamp());
        continue;
      }
      break;
    }
    const sc_core::sc_time issued = sc_core::sc_time_stamp();
    if (stop != sc_core::SC_ZERO_TIME && issued >= stop) break;

    const bool is_read = config_.read_fraction >= 1.0 ? true
                         : config_.read_fraction <= 0.0
                             ? false
                             : command_random_.uniform() < config_.read_fraction;
    const uint64_t address = address_of(k);
    tlm::tlm_generic_payload* gp = allocate();
    gp->acquire();
    uint8_t* data = gp->get_data_ptr();
    if (!is_read) {
      // Deterministic, recognisable write data: the low bytes of the address.
      for (unsigned i = 0; i < length; ++i) data[i] = static_cast<uint8_t>(address + i);
    }
    gp->set_command(is_read ? tlm::TLM_READ_COMMAND : tlm::TLM_WRITE_COMMAND);
    gp->set_address(address);
    gp->set_data_length(length);
    gp->set_streaming_width(length);
    gp->set_byte_enable_ptr(nullptr);
    gp->set_byte_enable_length(0);
    gp->set_dmi_allowed(false);
    gp->set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    AxiExtension* axi = gp->get_extension<AxiExtension>();
    *axi = axi_attributes(*gp, bus_bytes_);  // a fresh INCR description of this access
    axi->id = static_cast<uint32_t>(k % config_.outstanding);
    axi->qos = static_cast<uint8_t>(config_.qos);
    gp->get_extension<TransactionTiming>()->wait = sc_core::SC_ZERO_TIME;

    unsigned slot = 0;
    while (slot_busy_[slot]) ++slot;
    slot_busy_[slot] = true;
    in_flight_[gp] = InFlight{issued, slot};

    tlm::tlm_phase phase = tlm::BEGIN_REQ;
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    pending_request_ = gp;
    const tlm::tlm_sync_enum status = socket->nb_transport_fw(*gp, phase, delay);
    if (status == tlm::TLM_UPDATED && phase == tlm::END_REQ) {
      end_of_request(*gp, delay);
    } else if (status == tlm::TLM_UPDATED && phase == tlm::BEGIN_RESP) {
      end_of_request(*gp, delay);
      complete(*gp, sc_core::sc_time_stamp() + delay);
    } else if (status == tlm::TLM_COMPLETED) {
      end_of_request(*gp, delay);
      complete(*gp, sc_core::sc_time_stamp() + delay);
    }
  }
}

tlm::tlm_sync_enum TrafficGenerator::nb_transport_bw(tlm::tlm_generic_payload& gp,
                                                     tlm::tlm_phase& phase,
                                                     sc_core::sc_time& delay) {
  if (phase == tlm::END_REQ) {
    end_of_request(gp, delay);
    return tlm::TLM_ACCEPTED;
  }
  if (phase == tlm::BEGIN_RESP) {
    end_of_request(gp, delay);  // BEGIN_RESP implies END_REQ, for this transaction
    complete(gp, sc_core::sc_time_stamp() + delay);
    return tlm::TLM_COMPLETED;  // END_RESP at once: a generator always sinks responses
  }
  report_error(kMsgTraffic,
               "master '" + config_.name + "': unexpected phase " + std::string(phase.get_name()));
}

void TrafficGenerator::end_of_request(tlm::tlm_generic_payload& gp, const sc_core::sc_time& delay) {
  if (&gp != pending_request_) return;  // a response to an earlier request
  pending_request_ = nullptr;
  request_free_at_ = sc_core::sc_time_stamp() + delay;
  end_req_.notify(delay);
}

void TrafficGenerator::complete(tlm::tlm_generic_payload& gp, const sc_core::sc_time& at) {
  auto it = in_flight_.find(&gp);
  if (it == in_flight_.end()) {
    report_error(kMsgTraffic,
                 "master '" + config_.name + "': response to a transaction it has not issued");
  }
  const InFlight f = it->second;
  in_flight_.erase(it);
  slot_busy_[f.slot] = false;
  const bool is_read = gp.is_read();
  const uint64_t address = gp.get_address();
  if (gp.is_response_error()) {
    // An error response is a fault of the platform as configured: the run
    // ends with one line naming the master, the access and the time.
    master_stats_.error();
    report_error(kMsgTraffic, "master '" + config_.name + "': " + gp.get_response_string() +
                                  " for " + (is_read ? "read" : "write") + " of " +
                                  std::to_string(gp.get_data_length()) + " bytes at " +
                                  format_hex(address) + " " + time_text(f.issued));
  }
  const sc_core::sc_time waited = gp.get_extension<TransactionTiming>()->wait;
  master_stats_.record(is_read, gp.get_data_length(), at - f.issued, waited);
  if (tracer_.on(TraceCategory::Bus)) {
    tracer_.complete(TraceCategory::Bus, slot_tracks_[f.slot], is_read ? "read" : "write", f.issued,
                     at,
                     {{"addr", format_hex(address)},
                      {"bytes", static_cast<uint64_t>(gp.get_data_length())},
                      {"wait_ns", static_cast<double>(to_ps(waited)) * 1e-3}});
  }
  gp.release();
  response_.notify(at - sc_core::sc_time_stamp());
}

}  // namespace vp
