// A traffic generator: an AXI master that loads the memory system with a
// configured pattern (scenario `traffic:` list), over the TLM-2.0 AT base
// protocol with up to `outstanding` transactions in flight. Transaction k
// is due at start + k * burst_bytes / bandwidth (or back-to-back), and is
// issued at the first moment at or after that when (a) the generator is in
// an `on` period, (b) fewer than `outstanding` are in flight and (c) the
// previous request has been accepted (END_REQ). When the memory system is
// slower than the target the generator falls behind. Records latency from
// BEGIN_REQ to BEGIN_RESP (the last response beat) and queueing waits.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>

#include <memory>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "vp/bus/axi.h"
#include "vp/bus/master_stats.h"
#include "vp/bus/transaction_timing.h"
#include "vp/config/scenario.h"
#include "vp/kernel/random.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"

namespace vp {

class TrafficGenerator : public sc_core::sc_module, public tlm::tlm_mm_interface {
 public:
  tlm_utils::simple_initiator_socket<TrafficGenerator> socket;

  // `bus_bytes`: data width of the port it drives (AxSIZE of its beats).
  TrafficGenerator(sc_core::sc_module_name name, const TrafficConfig& config, uint64_t seed,
                   StatsRegistry& stats, Tracer& tracer, unsigned bus_bytes = 8);
  ~TrafficGenerator() override;

  // Address of transaction k (the random pattern draws from its stream).
  uint64_t address_of(uint64_t k);
  // Due time of transaction k under the target bandwidth alone...
  sc_core::sc_time scheduled_time(uint64_t k) const;
  // ...and with the on/off periods: one due in an off part moves to the
  // start of the next on part.
  sc_core::sc_time due_time(uint64_t k) const { return apply_on_off(scheduled_time(k)); }

  void free(tlm::tlm_generic_payload* gp) override;  // tlm_mm_interface

 private:
  struct InFlight {
    sc_core::sc_time issued;
    unsigned slot;  // trace sub-track, so slices on one track never overlap
  };
  void run();
  tlm::tlm_sync_enum nb_transport_bw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay);
  void complete(tlm::tlm_generic_payload& gp, const sc_core::sc_time& at);
  tlm::tlm_generic_payload* allocate();
  sc_core::sc_time apply_on_off(sc_core::sc_time t) const;

  TrafficConfig config_;
  unsigned bus_bytes_;
  Random address_random_;
  Random command_random_;
  uint64_t positions_;  // distinct transaction start offsets in the region

  std::vector<std::unique_ptr<tlm::tlm_generic_payload>> pool_;
  std::vector<tlm::tlm_generic_payload*> free_list_;
  std::vector<std::unique_ptr<uint8_t[]>> buffers_;
  std::map<tlm::tlm_generic_payload*, InFlight> in_flight_;
  std::vector<bool> slot_busy_;
  std::vector<TraceTrack> slot_tracks_;
  // The request whose END_REQ has not come yet, and when the request channel
  // is free again (END_REQ, or the BEGIN_RESP that implies it, plus its delay).
  tlm::tlm_generic_payload* pending_request_ = nullptr;
  sc_core::sc_time request_free_at_;
  void end_of_request(tlm::tlm_generic_payload& gp, const sc_core::sc_time& delay);
  sc_core::sc_event end_req_;
  sc_core::sc_event response_;

  MasterStats master_stats_;

  Tracer& tracer_;
};

}  // namespace vp
