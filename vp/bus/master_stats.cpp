#include "master_stats.h"

#include "vp/kernel/clock.h"

namespace vp {

MasterStats::MasterStats(StatsRegistry& stats, const std::string& master)
    : bytes_(stats.counter("bus.masters." + master + ".bytes")),
      reads_(stats.counter("bus.masters." + master + ".reads")),
      writes_(stats.counter("bus.masters." + master + ".writes")),
      errors_(stats.counter("bus.masters." + master + ".errors")),
      latency_(stats.histogram("bus.masters." + master + ".latency_ns", 1e-3)) {
  const std::string p = "bus.masters." + master;
  stats.value(p + ".transactions", [this] { return reads_.value() + writes_.value(); });
  stats.value(p + ".bandwidth_MBps", [this] {
    return megabytes_per_second(bytes_.value(), sc_core::sc_time_stamp().to_seconds());
  });
  stats.value(p + ".wait_ns", [this] { return static_cast<double>(wait_ps_) * 1e-3; });
}

void MasterStats::record(bool read, uint64_t bytes, const sc_core::sc_time& latency,
                         const sc_core::sc_time& waited) {
  bytes_.add(bytes);
  (read ? reads_ : writes_).add();
  latency_.add(to_ps(latency));
  wait_ps_ += to_ps(waited);
}

}  // namespace vp
