#include "axi_master.h"

#include <cstring>

#include "vp/bus/axi.h"
#include "vp/bus/transaction_timing.h"
#include "vp/config/units.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/report.h"

namespace vp {

namespace {
const char* kMsgMaster = "slamvp/bus";
}

AxiMasterPort::AxiMasterPort(sc_core::sc_module_name name, const std::string& master,
                             unsigned bus_bytes, unsigned outstanding, StatsRegistry& stats,
                             Tracer& tracer, const std::string& process)
    : sc_module(name),
      socket("socket"),
      bus_bytes_(bus_bytes),
      outstanding_(outstanding),
      stats_(stats, master),
      tracer_(tracer),
      slot_busy_(outstanding, false) {
  socket.register_nb_transport_bw(this, &AxiMasterPort::nb_transport_bw);
  for (unsigned i = 0; i < outstanding; ++i)
    slot_tracks_.push_back(
        tracer.track(process, i == 0 ? master : master + " [" + std::to_string(i) + "]"));
}

AxiMasterPort::AxiMasterPort(const Services& services, const std::string& engine,
                             unsigned bus_bytes, uint64_t outstanding, uint64_t max_burst_beats)
    : AxiMasterPort("master", engine, bus_bytes, static_cast<unsigned>(outstanding), services.stats,
                    services.tracer, engine) {
  burst_bytes_ = static_cast<unsigned>(max_burst_beats) * bus_bytes;
}

AxiMasterPort::~AxiMasterPort() = default;

void AxiMasterPort::free(tlm::tlm_generic_payload* gp) {
  free_list_.push_back(gp);
}

void AxiMasterPort::write(uint64_t address, const uint8_t* data, unsigned length, Done done) {
  issue(true, address, const_cast<uint8_t*>(data), length, std::move(done));
}

void AxiMasterPort::read(uint64_t address, uint8_t* read_into, unsigned length, Done done) {
  issue(false, address, read_into, length, std::move(done));
}

bool AxiMasterPort::can_issue() const {
  return in_flight_.size() < outstanding_ && !pending_request_ &&
         request_free_at_ <= sc_core::sc_time_stamp();
}

void AxiMasterPort::wait_for_room() {
  if (in_flight_.size() >= outstanding_)
    wait(response_);
  else if (pending_request_)
    wait(end_req_);
  else if (request_free_at_ > sc_core::sc_time_stamp())
    wait(request_free_at_ - sc_core::sc_time_stamp());
}

void AxiMasterPort::issue(bool is_write, uint64_t address, uint8_t* data, unsigned length,
                          Done done) {
  while (!can_issue()) wait_for_room();
  if (free_list_.empty()) {
    auto gp = std::make_unique<tlm::tlm_generic_payload>(this);
    gp->set_extension(new AxiExtension);  // owned by the payload
    gp->set_extension(new TransactionTiming);
    free_list_.push_back(gp.get());
    pool_.push_back(std::move(gp));
  }
  tlm::tlm_generic_payload* gp = free_list_.back();
  free_list_.pop_back();
  Buffer& buffer = buffers_[gp];
  if (buffer.size < length) {
    buffer.bytes = std::make_unique<uint8_t[]>(length);
    buffer.size = length;
  }
  if (is_write) std::memcpy(buffer.bytes.get(), data, length);
  gp->acquire();
  gp->set_command(is_write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  gp->set_address(address);
  gp->set_data_ptr(buffer.bytes.get());
  gp->set_data_length(length);
  gp->set_streaming_width(length);
  gp->set_byte_enable_ptr(nullptr);
  gp->set_byte_enable_length(0);
  gp->set_dmi_allowed(false);
  gp->set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  AxiExtension* axi = gp->get_extension<AxiExtension>();
  // The payload's own extension is from its last use: computed afresh.
  *axi = incr_attributes(address, length, bus_bytes_);
  axi->id = next_id_++ % outstanding_;
  axi->qos = qos_;
  gp->get_extension<TransactionTiming>()->wait = sc_core::SC_ZERO_TIME;
  unsigned slot = 0;
  while (slot_busy_[slot]) ++slot;
  slot_busy_[slot] = true;
  in_flight_.add(
      gp, InFlight{sc_core::sc_time_stamp(), is_write ? nullptr : data, std::move(done), slot});

  tlm::tlm_phase phase = tlm::BEGIN_REQ;
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  pending_request_ = gp;
  const tlm::tlm_sync_enum status = socket->nb_transport_fw(*gp, phase, delay);
  if (status == tlm::TLM_UPDATED && phase == tlm::END_REQ) {
    end_of_request(*gp, delay);
  } else if (status == tlm::TLM_COMPLETED ||
             (status == tlm::TLM_UPDATED && phase == tlm::BEGIN_RESP)) {
    if (status == tlm::TLM_UPDATED) {
      // A response on the return path ends with END_RESP on the forward path.
      tlm::tlm_phase end = tlm::END_RESP;
      sc_core::sc_time end_delay = delay;
      socket->nb_transport_fw(*gp, end, end_delay);
    }
    end_of_request(*gp, delay);
    complete(*gp, sc_core::sc_time_stamp() + delay);
  }
  // This request is accepted before the caller goes on (it may reuse its data).
  while (wait_for_acceptance && pending_request_ == gp) wait(end_req_);
}

tlm::tlm_sync_enum AxiMasterPort::nb_transport_bw(tlm::tlm_generic_payload& gp,
                                                  tlm::tlm_phase& phase, sc_core::sc_time& delay) {
  if (phase == tlm::END_REQ) {
    end_of_request(gp, delay);
    return tlm::TLM_ACCEPTED;
  }
  if (phase == tlm::BEGIN_RESP) {
    end_of_request(gp, delay);  // BEGIN_RESP implies END_REQ, for this transaction
    complete(gp, sc_core::sc_time_stamp() + delay);
    return tlm::TLM_COMPLETED;  // END_RESP at once
  }
  report_error(kMsgMaster, std::string(name()) + ": unexpected phase " + phase.get_name());
}

void AxiMasterPort::end_of_request(tlm::tlm_generic_payload& gp, const sc_core::sc_time& delay) {
  if (&gp != pending_request_) return;  // a response to an earlier request
  pending_request_ = nullptr;
  request_free_at_ = sc_core::sc_time_stamp() + delay;
  end_req_.notify(delay);
}

void AxiMasterPort::complete(tlm::tlm_generic_payload& gp, const sc_core::sc_time& at) {
  InFlight f;
  if (!in_flight_.remove(&gp, &f))
    report_error(kMsgMaster, std::string(name()) + ": response to a transaction it has not issued");
  slot_busy_[f.slot] = false;
  const bool ok = !gp.is_response_error();
  if (ok && f.read_into) std::memcpy(f.read_into, gp.get_data_ptr(), gp.get_data_length());
  const sc_core::sc_time waited = gp.get_extension<TransactionTiming>()->wait;
  if (ok)
    stats_.record(gp.is_read(), gp.get_data_length(), at - f.issued, waited);
  else
    stats_.error();
  if (tracer_.on(TraceCategory::Bus)) {
    const std::string address = format_hex(gp.get_address());
    const uint64_t bytes = gp.get_data_length();
    const double wait_ns = static_cast<double>(to_ps(waited)) * 1e-3;
    const char* what = gp.is_read() ? "read" : "write";
    if (trace_status)
      tracer_.complete(TraceCategory::Bus, slot_tracks_[f.slot], what, f.issued, at,
                       {{"addr", address},
                        {"bytes", bytes},
                        {"wait_ns", wait_ns},
                        {"status", gp.get_response_string()}});
    else
      tracer_.complete(TraceCategory::Bus, slot_tracks_[f.slot], what, f.issued, at,
                       {{"addr", address}, {"bytes", bytes}, {"wait_ns", wait_ns}});
  }
  if (f.done) f.done(gp, at);
  response_.notify(at - sc_core::sc_time_stamp());
  gp.release();
}

}  // namespace vp
