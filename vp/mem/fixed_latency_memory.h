// A memory with a fixed access latency and one shared data bus: the
// `fixed_latency` model of platform.ddr. Each access is accepted on the
// first controller clock edge at or after its arrival, waits its latency
// (read or write, in controller clocks), then occupies the data bus for
// ceil(bytes / bytes_per_clock) clocks, after any access already on it.
// Time spent waiting for the data bus is the access's queueing wait. Row
// buffers, banks and refresh belong to the detailed DDR3 model.
#pragma once

#include <tlm_utils/multi_passthrough_target_socket.h>

#include <map>
#include <memory>
#include <systemc>
#include <tlm>

#include "host_memory.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/payload_queue.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/kernel/windowed.h"
#include "vp/mem/ddr_config.h"

namespace vp {

class FixedLatencyMemory : public sc_core::sc_module {
 public:
  // Any number of initiators; AT (BEGIN_REQ accepted at once, BEGIN_RESP at
  // the end of the data) or b_transport.
  tlm_utils::multi_passthrough_target_socket<FixedLatencyMemory, 32, tlm::tlm_base_protocol_types,
                                             0, sc_core::SC_ZERO_OR_MORE_BOUND>
      socket;

  // Registers its figures under `stats_prefix` ("ddr").
  FixedLatencyMemory(sc_core::sc_module_name name, const DdrConfig& config, StatsRegistry& stats,
                     const std::string& stats_prefix, Tracer& tracer, Duration counter_window);

  HostMemory& storage() { return storage_; }

  // Writes the counter tracks; call once at the end of the run.
  void finish_trace(const sc_core::sc_time& end);

 private:
  void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  tlm::tlm_sync_enum nb_transport_fw(int id, tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay);
  unsigned transport_dbg(int id, tlm::tlm_generic_payload& gp);
  bool get_direct_mem_ptr(int id, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
  void response_thread();
  // The timing of one access arriving `delay` from now; returns the time
  // from now to its response.
  sc_core::sc_time serve(tlm::tlm_generic_payload& gp, const sc_core::sc_time& delay);

  DdrConfig config_;
  ClockDomain clock_;
  HostMemory storage_;
  uint64_t bytes_per_clock_;
  uint64_t data_bus_free_edge_ = 0;  // first clock edge at which the data bus is idle

  Counter& bytes_;
  Counter& reads_;
  Counter& writes_;
  Counter& busy_cycles_;
  Counter& errors_;
  Histogram& wait_;

  PayloadEventQueue<tlm::tlm_generic_payload> responses_;
  std::map<tlm::tlm_generic_payload*, int> binding_of_;
  std::map<int, sc_core::sc_event> end_resp_;

  Tracer& tracer_;
  TraceTrack track_;
  WindowedActivity activity_;
};

}  // namespace vp
