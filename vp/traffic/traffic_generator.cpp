#include "traffic_generator.h"

#include <cmath>

#include "vp/bus/transaction_timing.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/report.h"

namespace vp {

TrafficGenerator::TrafficGenerator(sc_core::sc_module_name name, const TrafficConfig& config,
                                   uint64_t seed, StatsRegistry& stats, Tracer& tracer)
    : sc_module(name),
      socket("socket"),
      config_(config),
      address_random_(seed, config.name + "/address"),
      command_random_(seed, config.name + "/command"),
      buffer_(config.burst_bytes.bytes),
      bytes_(stats.counter("bus.masters." + config.name + ".bytes")),
      reads_(stats.counter("bus.masters." + config.name + ".reads")),
      writes_(stats.counter("bus.masters." + config.name + ".writes")),
      errors_(stats.counter("bus.masters." + config.name + ".errors")),
      latency_(stats.histogram("bus.masters." + config.name + ".latency_ns", 1e-3)),
      tracer_(tracer),
      track_(tracer.track("traffic", config.name)) {
  const uint64_t burst = config_.burst_bytes.bytes;
  const uint64_t step = config_.pattern == "strided" ? config_.stride.bytes : burst;
  // Offsets 0, step, 2*step, ... whose whole burst fits in the region.
  positions_ = (config_.size.bytes - burst) / step + 1;

  const std::string p = "bus.masters." + config.name;
  stats.value(p + ".transactions", [this] { return reads_.value() + writes_.value(); });
  stats.value(p + ".bandwidth_MBps", [this] {
    return megabytes_per_second(bytes_.value(), sc_core::sc_time_stamp().to_seconds());
  });
  stats.value(p + ".wait_ns", [this] { return static_cast<double>(wait_ps_) * 1e-3; });
  SC_HAS_PROCESS(TrafficGenerator);
  SC_THREAD(run);
}

uint64_t TrafficGenerator::address_of(uint64_t k) {
  const uint64_t burst = config_.burst_bytes.bytes;
  if (config_.pattern == "random") return config_.base + address_random_.below(positions_) * burst;
  const uint64_t step = config_.pattern == "strided" ? config_.stride.bytes : burst;
  return config_.base + (k % positions_) * step;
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
  tlm::tlm_generic_payload& gp = payload_;
  TransactionTiming& timing = timing_;

  for (uint64_t k = 0;; ++k) {
    const sc_core::sc_time due = scheduled_time(k);
    if (due > sc_core::sc_time_stamp()) wait(due - sc_core::sc_time_stamp());
    const sc_core::sc_time issued = sc_core::sc_time_stamp();
    if (stop != sc_core::SC_ZERO_TIME && issued >= stop) break;

    const bool is_read = config_.read_fraction >= 1.0 ? true
                         : config_.read_fraction <= 0.0
                             ? false
                             : command_random_.uniform() < config_.read_fraction;
    const uint64_t address = address_of(k);
    if (!is_read) {
      // Deterministic, recognisable write data: the low bytes of the address.
      for (size_t i = 0; i < buffer_.size(); ++i) buffer_[i] = static_cast<uint8_t>(address + i);
    }
    gp.set_command(is_read ? tlm::TLM_READ_COMMAND : tlm::TLM_WRITE_COMMAND);
    gp.set_address(address);
    gp.set_data_ptr(buffer_.data());
    gp.set_data_length(static_cast<unsigned>(buffer_.size()));
    gp.set_streaming_width(static_cast<unsigned>(buffer_.size()));
    gp.set_byte_enable_ptr(nullptr);
    gp.set_byte_enable_length(0);
    gp.set_dmi_allowed(false);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    timing.wait = sc_core::SC_ZERO_TIME;

    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    // Attached only while in flight: a payload frees its extensions when destroyed.
    gp.set_extension(&timing);
    socket->b_transport(gp, delay);
    gp.clear_extension(&timing);
    wait(delay);

    if (gp.is_response_error()) {
      // An error response is a fault of the platform as configured: the run
      // ends with one line naming the master, the access and the time.
      errors_.add();
      report_error(kMsgTraffic, "master '" + config_.name + "': " + gp.get_response_string() + " for " +
                                    (is_read ? "read" : "write") + " of " + std::to_string(buffer_.size()) +
                                    " bytes at " + format_hex(address) + " " + time_text(issued));
    }
    const sc_core::sc_time done = sc_core::sc_time_stamp();
    bytes_.add(buffer_.size());
    (is_read ? reads_ : writes_).add();
    latency_.add(to_ps(done - issued));
    wait_ps_ += to_ps(timing.wait);
    if (tracer_.on(TraceCategory::Bus)) {
      tracer_.complete(TraceCategory::Bus, track_, is_read ? "read" : "write", issued, done,
                       {{"addr", format_hex(address)},
                        {"bytes", static_cast<uint64_t>(buffer_.size())},
                        {"wait_ns", static_cast<double>(to_ps(timing.wait)) * 1e-3}});
    }
  }
}

}  // namespace vp
