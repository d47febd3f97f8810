// The interconnect's and DDR3's acceptance: their figures in the named
// scenarios against values derived in the test from the scenarios' own
// parameters (loaded with the same loader the simulator uses), following the
// path documented in vp/bus/interconnect.h and vp/mem/ddr3_controller.h.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"
#include "vp/kernel/clock.h"
#include "vp/scenario/scenario.h"

using nlohmann::json;
using vp::ClockDomain;

namespace {

const std::string kScenarios = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/";

json run(const std::string& scenario, const std::string& out,
         const std::vector<std::string>& sets = {}) {
  std::vector<std::string> argv{SLAMVP_BINARY, "run", kScenarios + scenario,
                                "--out",       out,   "--quiet"};
  for (const auto& s : sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  const auto r = test::run_process(argv);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(test::read_file(out + "/metrics.json"));
}

const vp::BusPortConfig& bus_port(const vp::Scenario& s, const std::string& name) {
  for (const auto& p : s.platform.bus.ports) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no bus port " + name);
}

enum class Row { Hit, Closed, Miss };

// One read of `bytes` issued at t = 0 on `port`, alone in the system:
//   AR beat on the port clock, request_latency_cycles, the next switch edge,
//   the next DDR edge (port queue -> request queue -> scheduler on that edge),
//   [PRE, tRP] [ACT, tRCD] RD (+ tCCD per further burst), CL, BL/2 clocks of data,
//   the next port edge + response_latency_cycles, ceil(bytes / width) beats.
double unloaded_read_ns(const vp::Scenario& s, const std::string& port_name, Row row,
                        unsigned bytes) {
  const vp::BusPortConfig& p = bus_port(s, port_name);
  const ClockDomain port("port", p.clock), sw("switch", s.platform.bus.clock),
      ddr("ddr", s.platform.ddr.clock);
  const vp::Ddr3Params& t = s.platform.ddr.timing;
  const uint64_t at_switch_edge = sw.edge_at_or_after(port.edge(0 + 1 + p.request_latency_cycles));
  const uint64_t c = ddr.edge_at_or_after(sw.edge(at_switch_edge));
  const uint64_t first_cas = c + (row == Row::Hit      ? 0
                                  : row == Row::Closed ? t.t_rcd
                                                       : t.t_rp + t.t_rcd);
  const uint64_t burst_bytes = t.burst_length * (s.platform.ddr.width_bits / 8);
  const uint64_t bursts = (bytes + burst_bytes - 1) / burst_bytes;
  const uint64_t data_end = first_cas + (bursts - 1) * t.t_ccd + t.cl + t.burst_length / 2;
  const uint64_t back = port.edge_at_or_after(ddr.edge(data_end)) + p.response_latency_cycles;
  const uint64_t beats = (bytes + p.width_bits / 8 - 1) / (p.width_bits / 8);
  return port.edge(back + beats).to_seconds() * 1e9;
}

double mbps(const json& m, const char* master) {
  return m["bus"]["masters"][master]["bandwidth_MBps"];
}

}  // namespace

TEST(Contention, SingleReadLatencyIsTheSumOfTheDocumentedLatencies) {
  const std::string dir = test::fresh_directory("contention-single");
  const vp::Scenario s = vp::config::load_scenario(kScenarios + "ddr_rowhit.yaml");
  const json m =
      run("ddr_rowhit.yaml", dir + "/run", {"traffic.0.burst_bytes=128", "traffic.0.stop=1ns"});
  ASSERT_EQ(m["bus"]["masters"]["tg0"]["transactions"], 1);
  // The first access finds its bank closed: ACT, tRCD, then 4 BL8 bursts.
  EXPECT_NEAR(m["bus"]["masters"]["tg0"]["latency_ns"]["max"].get<double>(),
              unloaded_read_ns(s, "hp0", Row::Closed, 128), 0.0005);
}

TEST(Contention, SequentialSixteenBeatReadsReachThePathLimit) {
  const std::string dir = test::fresh_directory("contention-bandwidth");
  const vp::Scenario s = vp::config::load_scenario(kScenarios + "ddr_rowhit.yaml");
  const unsigned bytes = 16 * 8;  // 16 beats of the 64-bit port
  const json m = run("ddr_rowhit.yaml", dir + "/run",
                     {"traffic.0.burst_bytes=128", "traffic.0.outstanding=8"});
  const vp::BusPortConfig& p = bus_port(s, "hp0");
  // The path limit: the port's read-data channel, the DDR's data bus, or
  // what 8 outstanding reads of the unloaded latency can carry.
  const double port_limit =
      static_cast<double>(p.width_bits / 8) * static_cast<double>(p.clock.hz) / 1e6;
  const double ddr_limit =
      static_cast<double>(s.platform.ddr.width_bits / 8 * s.platform.ddr.transfers_per_clock) *
      static_cast<double>(s.platform.ddr.clock.hz) / 1e6;
  const double outstanding_limit = 8.0 * bytes / unloaded_read_ns(s, "hp0", Row::Hit, bytes) * 1e3;
  const double limit = std::min({port_limit, ddr_limit, outstanding_limit});
  EXPECT_NEAR(mbps(m, "tg0"), limit, 0.02 * limit);
  EXPECT_NEAR(m["bus"]["ports"]["hp0"]["utilization"].get<double>(), 1.0, 0.02);
}

// Random single-burst reads each need an ACT: at most four ACTs in any tFAW,
// so at most 4 bursts per tFAW clocks of the DDR.
double tfaw_bound_MBps(const vp::Scenario& s) {
  const vp::Ddr3Params& t = s.platform.ddr.timing;
  const double burst_bytes = static_cast<double>(t.burst_length * (s.platform.ddr.width_bits / 8));
  const double tfaw_s = static_cast<double>(t.t_faw) / static_cast<double>(s.platform.ddr.clock.hz);
  return 4.0 * burst_bytes / tfaw_s / 1e6;
}

double port_limit_MBps(const vp::Scenario& s, const std::string& port) {
  const vp::BusPortConfig& p = bus_port(s, port);
  return static_cast<double>(p.width_bits / 8) * static_cast<double>(p.clock.hz) / 1e6;
}

TEST(Contention, RoundRobinSplitsASaturatedDdrPortEvenly) {
  const std::string dir = test::fresh_directory("contention-rr");
  const vp::Scenario s = vp::config::load_scenario(kScenarios + "contention_rr.yaml");
  const json m = run("contention_rr.yaml", dir + "/run");
  const double a = mbps(m, "tg0"), b = mbps(m, "tg1"), total = a + b;
  EXPECT_NEAR(a / total, 0.5, 0.02);
  EXPECT_NEAR(b / total, 0.5, 0.02);
  // Two HP ports of random 32-byte reads: the banks work in parallel, and the
  // DRAM delivers at least 90 % of what tFAW allows (each port near its own limit).
  EXPECT_GT(total, 0.9 * tfaw_bound_MBps(s));
  EXPECT_LT(a, port_limit_MBps(s, "hp0"));
}

TEST(Contention, SaturatedRandomReadsBehindAFastInterconnectReachTheTfawBound) {
  // The two masters on ports four times as fast as an HP port, with 32 reads
  // in flight each: the interconnect cannot limit, the activate rate can.
  const std::string dir = test::fresh_directory("contention-tfaw");
  std::vector<std::string> sets;
  for (int i = 0; i < 2; ++i) {
    sets.push_back("platform.bus.ports." + std::to_string(i) + ".clock=600 MHz");
    sets.push_back("traffic." + std::to_string(i) + ".outstanding=32");
  }
  const vp::Scenario s = vp::config::load_scenario(kScenarios + "contention_rr.yaml", sets);
  const json m = run("contention_rr.yaml", dir + "/run", sets);
  const double total = mbps(m, "tg0") + mbps(m, "tg1");
  EXPECT_LT(total, port_limit_MBps(s, "hp0"));  // well inside what the ports carry
  EXPECT_GT(total, 0.9 * tfaw_bound_MBps(s));
  EXPECT_LE(m["ddr"]["bandwidth_MBps"].get<double>(), tfaw_bound_MBps(s));
}

TEST(Contention, TheInOrderSchedulerLetsABankInTrasHoldBackTheOthers) {
  // The scheduler before bank parallelism (one request at a time): the same
  // streams get much less than the tFAW bound.
  const std::string dir = test::fresh_directory("contention-in-order");
  const vp::Scenario s = vp::config::load_scenario(kScenarios + "contention_rr.yaml");
  const json in_order =
      run("contention_rr.yaml", dir + "/in_order", {"platform.ddr.scheduler=fr_fcfs_in_order"});
  const json parallel = run("contention_rr.yaml", dir + "/parallel");
  const double slow = mbps(in_order, "tg0") + mbps(in_order, "tg1");
  EXPECT_LT(slow, 0.7 * tfaw_bound_MBps(s));
  EXPECT_GT(mbps(parallel, "tg0") + mbps(parallel, "tg1"), 1.3 * slow);
}

TEST(Contention, FixedPriorityGivesTheHighMasterItsBandwidthAndTheOtherTheRest) {
  const std::string dir = test::fresh_directory("contention-priority");
  const vp::Scenario s = vp::config::load_scenario(kScenarios + "contention_priority.yaml");
  const double requested = s.traffic.at(0).bandwidth_MBps;
  const json prio = run("contention_priority.yaml", dir + "/prio");
  const json rr = run("contention_rr.yaml", dir + "/rr");
  const double capacity = mbps(rr, "tg0") + mbps(rr, "tg1");  // what the saturated path delivers
  EXPECT_NEAR(mbps(prio, "tg0"), requested, 0.02 * requested);
  // tg1 takes the rest, up to what its own port carries for it (its share in rr, port-bound).
  const double rest = std::min(capacity - requested, mbps(rr, "tg1"));
  EXPECT_NEAR(mbps(prio, "tg1"), rest, 0.02 * rest);
}

TEST(Contention, HigherQosHasLowerP99LatencyUnderSaturation) {
  const std::string dir = test::fresh_directory("contention-qos");
  const json m =
      run("contention_rr.yaml", dir + "/run", {"platform.bus.arbitration=qos", "traffic.0.qos=8"});
  const double hi = m["bus"]["masters"]["tg0"]["latency_ns"]["p99"],
               lo = m["bus"]["masters"]["tg1"]["latency_ns"]["p99"];
  EXPECT_LT(hi, lo);
  EXPECT_GT(mbps(m, "tg0"), mbps(m, "tg1"));
}

TEST(Contention, LatencyGrowsWithOfferedLoad) {
  const std::string dir = test::fresh_directory("contention-sweep");
  std::vector<double> latency;
  for (int load : {100, 400, 700, 900, 1000, 1100}) {
    const std::string bw = std::to_string(load);
    const json m = run(
        "contention_rr.yaml", dir + "/" + bw,
        {"traffic.0.bandwidth_MBps=" + bw, "traffic.1.bandwidth_MBps=" + bw, "run.sim_time=300us"});
    latency.push_back(m["bus"]["masters"]["tg0"]["latency_ns"]["mean"]);
  }
  for (size_t i = 1; i < latency.size(); ++i)
    EXPECT_GE(latency[i], latency[i - 1]) << "point " << i;
  EXPECT_GT(latency.back(), 1.5 * latency.front());
}

TEST(Contention, SequentialOverRandomBandwidthIsTheRowMissOverRowHitLatency) {
  const std::string dir = test::fresh_directory("contention-rowhit");
  const vp::Scenario s = vp::config::load_scenario(kScenarios + "ddr_rowhit.yaml");
  const json seq = run("ddr_rowhit.yaml", dir + "/seq");
  const json rnd = run("ddr_random.yaml", dir + "/rnd");
  // One read in flight: bandwidth = bytes / latency, so the ratio is the
  // latency ratio of a row miss (PRE + ACT first) to a row hit.
  const unsigned bytes = static_cast<unsigned>(s.traffic.at(0).burst_bytes.bytes);
  const double expected =
      unloaded_read_ns(s, "hp0", Row::Miss, bytes) / unloaded_read_ns(s, "hp0", Row::Hit, bytes);
  EXPECT_NEAR(mbps(seq, "tg0") / mbps(rnd, "tg0"), expected, 0.05 * expected);
  EXPECT_GT(seq["ddr"]["row_hit_rate"].get<double>(), 0.9);
  EXPECT_LT(rnd["ddr"]["row_hit_rate"].get<double>(), 0.1);
  // Refresh shows: one REF per tREFI of simulated time.
  const ClockDomain ddr("ddr", s.platform.ddr.clock);
  const uint64_t cycles = ddr.edge_at_or_before(vp::to_sc_time(s.run.sim_time));
  EXPECT_EQ(seq["ddr"]["refreshes"].get<uint64_t>(), cycles / s.platform.ddr.timing.t_refi);
}

TEST(Contention, FrFcfsTurnsTwoStreamsConflictingInOneBankIntoRowHits) {
  // Two sequential streams whose rows share banks: in arrival order every
  // access closes the other stream's row; FR-FCFS serves open-row hits first.
  const std::string dir = test::fresh_directory("contention-frfcfs");
  const std::vector<std::string> sequential{"traffic.0.pattern=sequential",
                                            "traffic.1.pattern=sequential", "run.sim_time=200us"};
  auto with = [&](const char* scheduler) {
    auto sets = sequential;
    sets.push_back(std::string("platform.ddr.scheduler=") + scheduler);
    return run("contention_rr.yaml", dir + "/" + scheduler, sets);
  };
  const json fr = with("fr_fcfs"), fc = with("fcfs");
  EXPECT_GT(fr["ddr"]["row_hit_rate"].get<double>(), 0.5);
  EXPECT_LT(fc["ddr"]["row_hit_rate"].get<double>(), 0.1);
  EXPECT_GT(fr["ddr"]["bandwidth_MBps"].get<double>(),
            2.0 * fc["ddr"]["bandwidth_MBps"].get<double>());
}

TEST(Contention, FixedPriorityServesTheHighMasterFirstWhenBothAskForMoreThanTheirShare) {
  // The DRAM as the bottleneck (one request at a time: about 1,556 MB/s for
  // two HP ports of about 1,200 MB/s each), both masters back-to-back with
  // more reads in flight (32) than the DDR's queues hold (8 + 16), so the
  // switch has both masters' requests to choose from. Fixed priority gives
  // the high master (hp0) what it gets alone, the low one the rest; round
  // robin splits evenly. A reversed priority fails both halves. (With 8 in
  // flight every request of both sits in the DDR's queues, which serve them
  // in arrival order: the switch's policy never decides.)
  const std::string dir = test::fresh_directory("contention-priority-greedy");
  std::vector<std::string> in_order{"platform.ddr.scheduler=fr_fcfs_in_order"};
  for (const char* i : {"0", "1"}) {
    in_order.push_back(std::string("traffic.") + i + ".outstanding=32");
    in_order.push_back(std::string("platform.bus.ports.") + i + ".read_outstanding=32");
  }
  auto with = [&](const std::string& name, std::vector<std::string> sets) {
    sets.insert(sets.end(), in_order.begin(), in_order.end());
    return run("contention_rr.yaml", dir + "/" + name, sets);
  };
  const json alone = with("alone", {"traffic.1.stop=1ns"});
  const json rr = with("rr", {});
  const json prio =
      with("prio", {"platform.bus.arbitration=fixed_priority", "platform.bus.ports.0.priority=1"});
  const double capacity = mbps(rr, "tg0") + mbps(rr, "tg1");
  const double high_alone = mbps(alone, "tg0");
  ASSERT_GT(2 * high_alone, capacity) << "the masters must ask for more than the DRAM gives";
  const double high = std::min(high_alone, capacity);
  EXPECT_NEAR(mbps(prio, "tg0"), high, 0.03 * high);
  EXPECT_NEAR(mbps(prio, "tg1"), capacity - high, 0.05 * (capacity - high));
  EXPECT_NEAR(mbps(rr, "tg0") / capacity, 0.5, 0.02);
}
