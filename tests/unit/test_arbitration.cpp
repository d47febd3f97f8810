// Arbitration policies told apart by the order of their grants: the switch's
// round robin, fixed priority and AxQOS, with a target that takes one burst at
// a time so requests queue at the switch; the DDR controller's port arbiter
// (round robin, fixed priority) and its qos_first rule, each alone. Every
// master asks for more than its share, so a policy that is not the one
// configured gives a different order.
#include <gtest/gtest.h>
#include <tlm_utils/peq_with_get.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "model_fixtures.h"
#include "vp/bus/interconnect.h"
#include "vp/kernel/clock.h"
#include "vp/mem/ddr3_controller.h"
#include "vp/scenario/scenario.h"

namespace {

using sc_core::SC_NS;
using sc_core::sc_time;
using test::ScriptedMaster;

// Stands for a DDR port that takes one burst at a time: each BEGIN_REQ is
// answered with BEGIN_RESP (which ends the request too) `hold` later. Logs
// which master each granted burst is from (by its address) and when.
struct OneAtATimeTarget : sc_core::sc_module {
  tlm_utils::simple_target_socket<OneAtATimeTarget> socket;
  sc_time hold;
  std::function<char(uint64_t)> master_of;
  std::string grants;
  std::vector<sc_time> grant_times;
  tlm_utils::peq_with_get<tlm::tlm_generic_payload> answers;
  OneAtATimeTarget(sc_core::sc_module_name n, sc_time hold_, std::function<char(uint64_t)> m)
      : sc_module(n), socket("socket"), hold(hold_), master_of(std::move(m)), answers("answers") {
    socket.register_nb_transport_fw(this, &OneAtATimeTarget::nb_transport_fw);
    SC_HAS_PROCESS(OneAtATimeTarget);
    SC_THREAD(answer);
  }
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_time& delay) {
    EXPECT_EQ(phase, tlm::BEGIN_REQ);
    grants += master_of(gp.get_address());
    grant_times.push_back(sc_core::sc_time_stamp() + delay);
    answers.notify(gp, delay + hold);
    return tlm::TLM_ACCEPTED;
  }
  void answer() {
    while (true) {
      wait(answers.get_event());
      while (tlm::tlm_generic_payload* gp = answers.get_next_transaction()) {
        gp->set_response_status(tlm::TLM_OK_RESPONSE);
        tlm::tlm_phase phase = tlm::BEGIN_RESP;
        sc_time zero = sc_core::SC_ZERO_TIME;
        EXPECT_EQ(socket->nb_transport_bw(*gp, phase, zero), tlm::TLM_COMPLETED);
      }
    }
  }
};

// Master A on hp0 queues 8 reads at t = 0; master B on hp1 (the same DDR
// port, hp01) 3 reads from `b_start`, while A's are still waiting. The
// target holds each burst `hold`, so the switch grants once per hold.
struct SwitchBench {
  vp::Scenario s;
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  std::string completions;
  static constexpr uint64_t kBase_B = 0x100000;
  std::unique_ptr<vp::Interconnect> bus;
  std::vector<std::unique_ptr<OneAtATimeTarget>> targets;
  std::unique_ptr<ScriptedMaster> a, b;
  sc_time hold{100, SC_NS};
  // `masters`: false leaves the ports free for a test's own masters.
  explicit SwitchBench(const std::function<void(vp::Scenario&)>& configure, bool masters = true) {
    configure(s);
    bus = std::make_unique<vp::Interconnect>("bus", s.platform.bus, s.platform.ddr, stats, tracer,
                                             vp::Duration::from_us(1));
    for (size_t i = 0; i < bus->ddr_sockets.size(); ++i) {
      targets.push_back(std::make_unique<OneAtATimeTarget>(
          ("ddr" + std::to_string(i)).c_str(), hold,
          [](uint64_t address) { return address >= kBase_B ? 'B' : 'A'; }));
      bus->ddr_sockets[i]->bind(targets.back()->socket);
    }
    if (!masters) return;
    a = std::make_unique<ScriptedMaster>("a", ScriptedMaster::Script{'A', "R", 0, 0x1000, 0, 8},
                                         stats, tracer, &completions);
    ScriptedMaster::Script late{'B', "R", kBase_B, 0x1000, 0, 3};
    late.start = sc_time(20, SC_NS);
    b = std::make_unique<ScriptedMaster>("b", late, stats, tracer, &completions);
    bus->attach(a->port.socket, "hp0");
    bus->attach(b->port.socket, "hp1");
  }
  const OneAtATimeTarget& hp01(bool writes = false) const {
    for (size_t i = 0; i < s.platform.ddr.ports.size(); ++i) {
      if (s.platform.ddr.ports[i].name == "hp01") return *targets[2 * i + (writes ? 1 : 0)];
    }
    throw std::runtime_error("no DDR port hp01");
  }
  const OneAtATimeTarget& hp01_reads() const { return hp01(false); }
  // After the first, every grant comes on the first switch edge at or after
  // the target ended the previous one (all bursts are waiting by then).
  void expect_one_grant_per_hold() const {
    const OneAtATimeTarget& t = hp01_reads();
    const vp::ClockDomain sw("switch", s.platform.bus.clock);
    ASSERT_EQ(t.grant_times.size(), 11u);
    for (size_t k = 1; k < t.grant_times.size(); ++k) {
      EXPECT_EQ(t.grant_times[k], sw.edge(sw.edge_at_or_after(t.grant_times[k - 1] + hold)))
          << "grant " << k;
    }
  }
};

void run_for(double us) {
  sc_core::sc_start(sc_time(us, sc_core::SC_US));
}

}  // namespace

TEST(SwitchArbitration, RoundRobinAlternatesUnequalMastersInGrantOrder) {
  // A is first (the round starts at port 0) and has five more waiting than B:
  // round robin alternates while both wait, then serves A's rest. First come
  // first served would give AAAAAAAABBB (A's bursts all arrived before B's).
  SwitchBench bench([](vp::Scenario&) {});
  run_for(5);
  EXPECT_EQ(bench.hp01_reads().grants, "ABABABAAAAA");
  bench.expect_one_grant_per_hold();
  EXPECT_EQ(bench.completions, "ABABABAAAAA");
}

TEST(SwitchArbitration, FixedPriorityServesTheHighPortWheneverItWaits) {
  // hp1 has the higher priority: once B's bursts are waiting they all go
  // before A's, which asked first and for more.
  SwitchBench bench([](vp::Scenario& s) {
    s.platform.bus.arbitration = "fixed_priority";
    s.platform.bus.ports[1].priority = 1;
  });
  ASSERT_EQ(bench.s.platform.bus.ports[1].name, "hp1");
  run_for(5);
  EXPECT_EQ(bench.hp01_reads().grants, "ABBBAAAAAAA");
  bench.expect_one_grant_per_hold();
}

TEST(SwitchArbitration, QosServesTheHigherAxQosFirstWithEqualPortPriorities) {
  SwitchBench bench([](vp::Scenario& s) { s.platform.bus.arbitration = "qos"; });
  bench.b->port.set_qos(4);
  run_for(5);
  EXPECT_EQ(bench.hp01_reads().grants, "ABBBAAAAAAA");
  bench.expect_one_grant_per_hold();
}

TEST(SwitchArbitration, QosIgnoredUnderRoundRobin) {
  // The same AxQOS as above does not change round robin's order.
  SwitchBench bench([](vp::Scenario&) {});
  bench.b->port.set_qos(4);
  run_for(5);
  EXPECT_EQ(bench.hp01_reads().grants, "ABABABAAAAA");
}

TEST(SwitchChannels, AWriteHoldsTheWChannelForItsBeatsAndAReadBesideItIsNotDelayed) {
  // One master on hp0: a 128-byte write, then at once a 128-byte read. The
  // write's 16 beats hold the W channel; its burst goes to the switch after
  // the last beat and the register slice, and its B response comes on the
  // next port edge after the DDR's answer plus the slice back. The read
  // uses AR, the switch's read channel and R: it completes as if alone.
  SwitchBench bench([](vp::Scenario&) {}, false);
  ScriptedMaster m("m", ScriptedMaster::Script{'M', "WR", 0, 0x1000, 0, 2, 128}, bench.stats,
                   bench.tracer, nullptr);
  bench.bus->attach(m.port.socket, "hp0");
  run_for(5);
  const vp::BusPortConfig& p = bench.s.platform.bus.ports[0];
  ASSERT_EQ(p.name, "hp0");
  const vp::ClockDomain port("hp0", p.clock), sw("switch", bench.s.platform.bus.clock);
  const uint64_t beats = 128 / (p.width_bits / 8);
  auto granted = [&](uint64_t ready_edge) {
    return sw.edge(sw.edge_at_or_after(port.edge(ready_edge + p.request_latency_cycles)));
  };
  auto back = [&](sc_time answered) {
    return port.edge_at_or_after(answered) + p.response_latency_cycles;
  };
  const sc_time write_grant = granted(0 + beats), read_grant = granted(0 + 1);
  ASSERT_EQ(bench.hp01(true).grant_times.size(), 1u);
  ASSERT_EQ(bench.hp01(false).grant_times.size(), 1u);
  EXPECT_EQ(bench.hp01(true).grant_times[0], write_grant);
  EXPECT_EQ(bench.hp01(false).grant_times[0], read_grant);
  ASSERT_EQ(m.done_at.size(), 2u);
  const sc_time read_done = port.edge(back(read_grant + bench.hold) + beats);
  const sc_time write_done = port.edge(back(write_grant + bench.hold));  // one B beat
  EXPECT_EQ(m.done_at[0], std::min(read_done, write_done));
  EXPECT_EQ(m.done_at[1], std::max(read_done, write_done));
  EXPECT_LT(read_grant, write_grant);  // the read passed the write it followed
}

namespace {

// An initiator that never sends: fills a DDR socket binding nobody uses.
struct Idle : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<Idle> socket;
  explicit Idle(sc_core::sc_module_name n) : sc_module(n), socket("socket") {}
};

// The DDR controller alone with two ports, "a" and "b" (their reads are
// bindings 0 and 2): master A on a, master B on b, each with 8 reads in
// flight. Addresses are distinct rows of bank 0 (row:bank:column order: a
// row of every bank lies between two rows of one bank), so no access is a
// row hit and every access waits for the one bank: the order of service is
// the order of the scheduler's choices.
struct DdrBench {
  vp::DdrConfig config;
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  std::string completions;
  std::unique_ptr<vp::Ddr3Controller> ddr;
  std::unique_ptr<ScriptedMaster> a, b;
  std::unique_ptr<Idle> a_writes;
  DdrBench() {
    config.size = vp::ByteSize{64 << 20};
    config.ports = {{"a", 8, 0}, {"b", 8, 0}};
  }
  void build(unsigned a_count, unsigned b_count, sc_time b_start) {
    const uint64_t row = config.timing.banks * config.timing.row_bytes();
    ASSERT_EQ(vp::ddr3_map(config.timing, row).bank, vp::ddr3_map(config.timing, 0).bank);
    ASSERT_NE(vp::ddr3_map(config.timing, row).row, vp::ddr3_map(config.timing, 0).row);
    ddr = std::make_unique<vp::Ddr3Controller>("ddr", config, stats, tracer,
                                               vp::Duration::from_us(1));
    a = std::make_unique<ScriptedMaster>("a", ScriptedMaster::Script{'A', "R", 0, row, 0, a_count},
                                         stats, tracer, &completions);
    ScriptedMaster::Script second{'B', "R", 100 * row, row, 0, b_count};
    second.start = b_start;
    b = std::make_unique<ScriptedMaster>("b", second, stats, tracer, &completions);
    a_writes = std::make_unique<Idle>("a_writes");
    a->port.socket.bind(ddr->socket);
    a_writes->socket.bind(ddr->socket);
    b->port.socket.bind(ddr->socket);
  }
};

}  // namespace

TEST(DdrPortArbitration, RoundRobinAlternatesThePortsIntoTheRequestQueue) {
  // A request queue of one and FCFS: requests are served in the order the
  // port arbiter moves them in. Both port queues fill at t = 0.
  DdrBench bench;
  bench.config.queue_depth = 1;
  bench.config.scheduler = "fcfs";
  bench.build(6, 6, sc_core::SC_ZERO_TIME);
  run_for(5);
  EXPECT_EQ(bench.completions, "ABABABABABAB");
}

TEST(DdrPortArbitration, FixedPriorityDrainsTheHighPortFirst) {
  DdrBench bench;
  bench.config.queue_depth = 1;
  bench.config.scheduler = "fcfs";
  bench.config.port_arbitration = "fixed_priority";
  bench.config.ports[1].priority = 1;  // port b
  bench.build(6, 6, sc_core::SC_ZERO_TIME);
  run_for(5);
  EXPECT_EQ(bench.completions, "BBBBBBAAAAAA");
}

TEST(DdrQosFirst, TheHigherAxQosGoesBeforeOlderRequestsOnlyWithQosFirst) {
  // A's 8 reads are in the request queue from t = 0; B's 8, with AxQOS 8,
  // arrive from 30 ns while most of A's still wait for the bank. qos_first:
  // B's are served as soon as they are there, all before A's rest. Without
  // it FR-FCFS takes the oldest (no request hits a row): A's, then B's.
  DdrBench bench;
  bench.build(8, 8, sc_time(30, SC_NS));
  bench.b->port.set_qos(8);
  run_for(5);
  const std::string& c = bench.completions;
  ASSERT_EQ(c.size(), 16u);
  const size_t first_b = c.find('B');
  EXPECT_EQ(c.substr(first_b, 8), "BBBBBBBB") << c;
  EXPECT_LE(first_b, 2u) << c;  // what was already under way when B's came
}

TEST(DdrQosFirst, WithoutQosFirstTheOldestRequestGoesFirst) {
  DdrBench bench;
  bench.config.qos_first = false;
  bench.build(8, 8, sc_time(30, SC_NS));
  bench.b->port.set_qos(8);
  run_for(5);
  EXPECT_EQ(bench.completions, "AAAAAAAABBBBBBBB");
}
