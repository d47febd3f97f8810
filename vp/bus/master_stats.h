// The figures every bus master reports under bus.masters.NAME: bytes,
// transactions (reads, writes), errors, bandwidth over the run, latency
// percentiles (issue to response) and the summed time spent waiting in queues.
#pragma once

#include <string>
#include <systemc>

#include "vp/kernel/stats.h"

namespace vp {

class MasterStats {
 public:
  MasterStats(StatsRegistry& stats, const std::string& master);

  // One completed transaction: `latency` from issue to response, `waited` of it in queues.
  void record(bool read, uint64_t bytes, const sc_core::sc_time& latency,
              const sc_core::sc_time& waited);
  void error() { errors_.add(); }

 private:
  Counter& bytes_;
  Counter& reads_;
  Counter& writes_;
  Counter& errors_;
  Histogram& latency_;
  uint64_t wait_ps_ = 0;
};

}  // namespace vp
