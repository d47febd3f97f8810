#include "traffic_generator.h"

#include <cmath>

#include "vp/kernel/clock.h"
#include "vp/kernel/report.h"

namespace vp {

TrafficGenerator::TrafficGenerator(sc_core::sc_module_name name, const TrafficConfig& config,
                                   uint64_t seed, StatsRegistry& stats, Tracer& tracer,
                                   unsigned bus_bytes)
    : sc_module(name),
      master("master", config.name, bus_bytes, static_cast<unsigned>(config.outstanding), stats,
             tracer, "traffic"),
      config_(config),
      address_random_(seed, config.name + "/address"),
      command_random_(seed, config.name + "/command") {
  master.set_qos(static_cast<uint8_t>(config.qos));
  master.trace_status = false;
  master.wait_for_acceptance = false;  // run() waits for the request channel itself
  const uint64_t burst = config_.burst_bytes.bytes;
  const uint64_t step = config_.pattern == "strided" ? config_.stride.bytes : burst;
  // Offsets 0, step, 2*step, ... whose whole burst fits in the region.
  positions_ = (config_.size.bytes - burst) / step + 1;
  SC_HAS_PROCESS(TrafficGenerator);
  SC_THREAD(run);
}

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

void TrafficGenerator::run() {
  const sc_core::sc_time stop = config_.stop.ps ? ps_time(config_.stop.ps) : sc_core::SC_ZERO_TIME;
  const unsigned length = static_cast<unsigned>(config_.burst_bytes.bytes);
  std::vector<uint8_t> data(length);
  for (uint64_t k = 0;; ++k) {
    // Wait for the due time, an on period, a free slot and the previous END_REQ.
    while (true) {
      const sc_core::sc_time due =
          apply_on_off(std::max(scheduled_time(k), sc_core::sc_time_stamp()));
      if (due > sc_core::sc_time_stamp()) wait(due - sc_core::sc_time_stamp());
      if (master.can_issue()) break;
      master.wait_for_room();
    }
    const sc_core::sc_time issued = sc_core::sc_time_stamp();
    if (stop != sc_core::SC_ZERO_TIME && issued >= stop) break;

    const bool is_read = config_.read_fraction >= 1.0 ? true
                         : config_.read_fraction <= 0.0
                             ? false
                             : command_random_.uniform() < config_.read_fraction;
    const uint64_t address = address_of(k);
    // An error response is a fault of the platform as configured: the run
    // ends with one line naming the master, the access and the time.
    auto done = [this, issued](const tlm::tlm_generic_payload& gp, const sc_core::sc_time&) {
      if (!gp.is_response_error()) return;
      report_error(kMsgTraffic, "master '" + config_.name + "': " + gp.get_response_string() +
                                    " for " + (gp.is_read() ? "read" : "write") + " of " +
                                    std::to_string(gp.get_data_length()) + " bytes at " +
                                    format_hex(gp.get_address()) + " " + time_text(issued));
    };
    if (is_read) {
      master.read(address, nullptr, length, done);
    } else {
      // Deterministic, recognisable write data: the low bytes of the address.
      for (unsigned i = 0; i < length; ++i) data[i] = static_cast<uint8_t>(address + i);
      master.write(address, data.data(), length, done);
    }
  }
}

}  // namespace vp
