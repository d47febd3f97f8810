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

#include <string>
#include <systemc>
#include <vector>

#include "vp/bus/axi_master.h"
#include "vp/kernel/random.h"
#include "vp/traffic/traffic_config.h"

namespace vp {

class TrafficGenerator : public sc_core::sc_module {
 public:
  AxiMasterPort master;  // the AT protocol, statistics and bus slices
  decltype(master.socket)& socket = master.socket;

  // `bus_bytes`: data width of the port it drives (AxSIZE of its beats).
  TrafficGenerator(sc_core::sc_module_name name, const TrafficConfig& config, uint64_t seed,
                   StatsRegistry& stats, Tracer& tracer, unsigned bus_bytes = 8);

  // Address of transaction k (the random pattern draws from its stream).
  uint64_t address_of(uint64_t k);
  // Due time of transaction k under the target bandwidth alone...
  sc_core::sc_time scheduled_time(uint64_t k) const;
  // ...and with the on/off periods: one due in an off part moves to the
  // start of the next on part.
  sc_core::sc_time due_time(uint64_t k) const { return apply_on_off(scheduled_time(k)); }

 private:
  void run();
  sc_core::sc_time apply_on_off(sc_core::sc_time t) const;

  TrafficConfig config_;
  Random address_random_;
  Random command_random_;
  uint64_t positions_;  // distinct transaction start offsets in the region
};

}  // namespace vp
