// A traffic generator: a bus master that loads the memory system with a
// configured pattern (scenario `traffic:` list). It issues one transaction
// at a time (blocking b_transport), at the times its target bandwidth gives
// (transaction k at start + k * burst_bytes / bandwidth), or back-to-back;
// when the memory is slower than the target it issues as soon as the
// previous transaction completes, and falls behind. Records per-transaction
// latency (issue to response) and the time spent waiting in queues.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>

#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "vp/bus/transaction_timing.h"
#include "vp/config/scenario.h"
#include "vp/kernel/random.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"

namespace vp {

class TrafficGenerator : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<TrafficGenerator> socket;

  TrafficGenerator(sc_core::sc_module_name name, const TrafficConfig& config, uint64_t seed,
                   StatsRegistry& stats, Tracer& tracer);

  // Address of transaction k (pure function of the configuration and the
  // random stream; exposed for tests).
  uint64_t address_of(uint64_t k);
  // Scheduled issue time of transaction k under the target bandwidth.
  sc_core::sc_time scheduled_time(uint64_t k) const;

 private:
  void run();

  TrafficConfig config_;
  Random address_random_;
  Random command_random_;
  uint64_t positions_;  // distinct transaction start offsets in the region
  std::vector<uint8_t> buffer_;
  // Members, not locals of run(): a thread still waiting when the simulation
  // ends is never unwound, and the payload owns its extension array.
  tlm::tlm_generic_payload payload_;
  TransactionTiming timing_;

  Counter& bytes_;
  Counter& reads_;
  Counter& writes_;
  Counter& errors_;
  uint64_t wait_ps_ = 0;  // summed queueing wait, reported as wait_ns
  Histogram& latency_;

  Tracer& tracer_;
  TraceTrack track_;
};

}  // namespace vp
