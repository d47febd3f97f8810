// Traffic generators: schedule, address patterns, and figures measured
// against a memory whose timing is worked out by hand.
#include <gtest/gtest.h>
#include <tlm_utils/simple_target_socket.h>

#include <set>

#include "vp/bus/interconnect.h"
#include "vp/mem/fixed_latency_memory.h"
#include "vp/scenario/scenario.h"
#include "vp/traffic/traffic_generator.h"

using vp::ps_time;

namespace {

vp::TrafficConfig generator(const std::string& name) {
  vp::TrafficConfig t;
  t.name = name;
  t.base = 0x1000;
  t.size = vp::ByteSize{256};
  t.burst_bytes = vp::ByteSize{64};
  return t;
}

// 500 MHz (2 ns clock), 8 bytes per clock, read latency 10, write latency 5.
vp::DdrConfig simple_memory() {
  vp::DdrConfig c;
  c.size = vp::ByteSize{1 << 20};
  c.clock = vp::Frequency{500'000'000};
  c.read_latency_cycles = 10;
  c.write_latency_cycles = 5;
  return c;
}

// The statistics, the tracer and the hand-timed memory above.
class TrafficOnMemory : public ::testing::Test {
 protected:
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::FixedLatencyMemory mem{"ddr", simple_memory(), stats,
                             "ddr", tracer,          vp::Duration::from_us(1)};
};

}  // namespace

TEST(TrafficGenerator, ScheduleFollowsTheTargetBandwidthFromStart) {
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::TrafficConfig t = generator("g");
  t.bandwidth_MBps = 100;  // 64 B every 640 ns
  t.start = vp::Duration::from_us(1);
  vp::TrafficGenerator g("g", t, 1, stats, tracer);
  EXPECT_EQ(g.scheduled_time(0), ps_time(1'000'000));
  EXPECT_EQ(g.scheduled_time(3), ps_time(1'000'000 + 3 * 640'000));
  EXPECT_EQ(g.scheduled_time(1'000'000), ps_time(1'000'000 + 640'000'000'000ull));
}

TEST(TrafficGenerator, SequentialAndStridedPatternsWrapInsideTheRegion) {
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::TrafficGenerator seq("seq", generator("seq"), 1, stats, tracer);
  std::vector<uint64_t> got;
  for (uint64_t k = 0; k < 6; ++k) got.push_back(seq.address_of(k));
  EXPECT_EQ(got, (std::vector<uint64_t>{0x1000, 0x1040, 0x1080, 0x10c0, 0x1000, 0x1040}));

  vp::TrafficConfig s = generator("strided");
  s.pattern = "strided";
  s.stride = vp::ByteSize{96};  // offsets 0, 96, 192 fit a 64-byte burst in 256 bytes
  vp::TrafficGenerator strided("strided", s, 1, stats, tracer);
  got.clear();
  for (uint64_t k = 0; k < 4; ++k) got.push_back(strided.address_of(k));
  EXPECT_EQ(got, (std::vector<uint64_t>{0x1000, 0x1060, 0x10c0, 0x1000}));
}

TEST(TrafficGenerator, RandomAddressesAreAlignedInRangeAndSeeded) {
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::TrafficConfig r = generator("r");
  r.pattern = "random";
  r.size = vp::ByteSize{64 * 1024};
  vp::TrafficGenerator a("a", r, 7, stats, tracer);
  // Same name and seed in another platform (its own registry): the same stream.
  vp::StatsRegistry other_stats;
  vp::TrafficGenerator same_seed("same", r, 7, other_stats, tracer);
  vp::TrafficConfig r2 = r;
  r2.name = "r2";
  vp::TrafficGenerator other_name("other", r2, 7, stats, tracer);
  std::set<uint64_t> distinct;
  bool differs = false;
  for (uint64_t k = 0; k < 1000; ++k) {
    const uint64_t addr = a.address_of(k);
    EXPECT_EQ(addr % 64, 0u);
    EXPECT_GE(addr, 0x1000u);
    EXPECT_LE(addr + 64, 0x1000u + 64 * 1024);
    EXPECT_EQ(addr, same_seed.address_of(k));
    differs |= addr != other_name.address_of(k);
    distinct.insert(addr);
  }
  EXPECT_TRUE(differs);
  EXPECT_GT(distinct.size(), 500u);  // 1024 positions: a spread, not a constant
}

TEST_F(TrafficOnMemory, RateLimitedWritesHaveTheUnloadedLatency) {
  vp::TrafficConfig t = generator("w");
  t.read_fraction = 0;
  t.bandwidth_MBps = 320;                // 64 B every 200 ns = 100 clocks
  t.stop = vp::Duration::from_ns(1000);  // issues at 0, 200, ..., 800 ns
  vp::TrafficGenerator g("w", t, 1, stats, tracer);
  g.socket.bind(mem.socket);
  sc_core::sc_start(sc_core::sc_time(2, sc_core::SC_US));

  const nlohmann::json j = stats.to_json()["bus"]["masters"]["w"];
  EXPECT_EQ(j["transactions"], 5);
  EXPECT_EQ(j["writes"], 5);
  EXPECT_EQ(j["bytes"], 320);
  // 5 clocks of latency + 64/8 = 8 beats = 13 clocks = 26 ns, every time.
  EXPECT_DOUBLE_EQ(j["latency_ns"]["min"].get<double>(), 26.0);
  EXPECT_DOUBLE_EQ(j["latency_ns"]["max"].get<double>(), 26.0);
  EXPECT_DOUBLE_EQ(j["wait_ns"].get<double>(), 0.0);
  // The data written is the low byte of each address, at the wrapped addresses.
  EXPECT_EQ(mem.storage().data()[0x1000], 0x00);
  EXPECT_EQ(mem.storage().data()[0x1041], 0x41);
  EXPECT_EQ(mem.storage().data()[0x10ff], 0xff);
}

TEST_F(TrafficOnMemory, TwoBackToBackReadersContendForTheDataBus) {
  vp::TrafficConfig a = generator("a"), b = generator("b");
  a.stop = b.stop = vp::Duration::from_ns(1);  // one transaction each, both at t = 0
  vp::TrafficGenerator ga("a", a, 1, stats, tracer), gb("b", b, 1, stats, tracer);
  ga.socket.bind(mem.socket);
  gb.socket.bind(mem.socket);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_US));

  const nlohmann::json m = stats.to_json()["bus"]["masters"];
  const double la = m["a"]["latency_ns"]["max"], lb = m["b"]["latency_ns"]["max"];
  const double wa = m["a"]["wait_ns"], wb = m["b"]["wait_ns"];
  // The first served: 10 clocks latency + 8 beats = 36 ns. The second's data
  // is ready at clock 10 but the bus is busy until clock 18: 16 ns of wait,
  // done at clock 26 = 52 ns.
  EXPECT_DOUBLE_EQ(std::min(la, lb), 36.0);
  EXPECT_DOUBLE_EQ(std::max(la, lb), 52.0);
  EXPECT_DOUBLE_EQ(std::min(wa, wb), 0.0);
  EXPECT_DOUBLE_EQ(std::max(wa, wb), 16.0);
  EXPECT_EQ(stats.to_json()["ddr"]["busy_cycles"], 16);
}

TEST_F(TrafficOnMemory, KeepsUpToItsOutstandingLimitInFlight) {
  vp::TrafficConfig t = generator("g");
  t.outstanding = 4;
  t.stop = vp::Duration::from_ns(1);  // everything that issues at t = 0
  vp::TrafficGenerator g("g", t, 1, stats, tracer);
  g.socket.bind(mem.socket);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_US));
  // Four reads issued at 0 (the memory takes each request at once), served
  // one after another on the data bus: done at clocks 18, 26, 34, 42.
  const nlohmann::json j = stats.to_json()["bus"]["masters"]["g"];
  EXPECT_EQ(j["transactions"], 4);
  EXPECT_DOUBLE_EQ(j["latency_ns"]["min"].get<double>(), 36.0);
  EXPECT_DOUBLE_EQ(j["latency_ns"]["max"].get<double>(), 84.0);
  EXPECT_DOUBLE_EQ(j["wait_ns"].get<double>(), 16.0 + 32.0 + 48.0);
}

TEST(TrafficGenerator, OnOffPeriodsPauseIssuing) {
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::TrafficConfig t = generator("g");
  t.bandwidth_MBps = 64;  // one every 1 us
  t.on = vp::Duration::from_us(3);
  t.off = vp::Duration::from_us(2);
  vp::TrafficGenerator g("g", t, 1, stats, tracer);
  // Periods of 5 us: on for [0, 3), off for [3, 5). Due at 0, 1, 2 us; 3
  // and 4 us fall in the off part and move to 5 us; 8 us moves to 10 us.
  EXPECT_EQ(g.due_time(2), ps_time(2'000'000));
  EXPECT_EQ(g.due_time(3), ps_time(5'000'000));
  EXPECT_EQ(g.due_time(4), ps_time(5'000'000));
  EXPECT_EQ(g.due_time(5), ps_time(5'000'000));
  EXPECT_EQ(g.due_time(7), ps_time(7'000'000));
  EXPECT_EQ(g.due_time(8), ps_time(10'000'000));
}

TEST(TrafficGenerator, DecodeErrorFromTheInterconnectEndsTheRun) {
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::Scenario s;
  s.platform.ddr.size = vp::ByteSize{1 << 20};
  vp::Interconnect bus("bus", s.platform.bus, s.platform.ddr, stats, tracer,
                       vp::Duration::from_us(1));
  vp::FixedLatencyMemory mem("ddr", simple_memory(), stats, "ddr", tracer,
                             vp::Duration::from_us(1));
  for (auto& socket : bus.ddr_sockets) socket->bind(mem.socket);
  vp::TrafficConfig t = generator("g");
  t.base = 0x40000000;  // beyond the 1 MiB DDR: DECERR
  t.start = vp::Duration::from_ns(30);
  vp::TrafficGenerator g("g", t, 1, stats, tracer);
  bus.attach(g.socket, "hp0");
  try {
    sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_US));
    FAIL() << "the simulation should have stopped with an error";
  } catch (const sc_core::sc_report& r) {
    EXPECT_EQ(std::string(r.get_msg_type()), "slamvp/traffic");
    EXPECT_EQ(std::string(r.get_msg()),
              "master 'g': TLM_ADDRESS_ERROR_RESPONSE for read of 64 bytes at 0x40000000 at 30 ns");
  }
  EXPECT_EQ(stats.to_json()["bus"]["masters"]["g"]["errors"], 1);
  EXPECT_EQ(stats.to_json()["bus"]["masters"]["g"]["transactions"], 0);
}

namespace {
// Takes the first request at once and answers it at 10 ns; holds the second
// request's END_REQ until 50 ns; takes later requests at once, never answering.
struct SlowSecondRequestTarget : sc_core::sc_module {
  tlm_utils::simple_target_socket<SlowSecondRequestTarget> socket;
  std::vector<tlm::tlm_generic_payload*> requests;
  std::vector<sc_core::sc_time> begin_times;

  explicit SlowSecondRequestTarget(sc_core::sc_module_name name)
      : sc_module(name), socket("socket") {
    socket.register_nb_transport_fw(this, &SlowSecondRequestTarget::nb_transport_fw);
    SC_HAS_PROCESS(SlowSecondRequestTarget);
    SC_THREAD(script);
  }
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time&) {
    if (phase != tlm::BEGIN_REQ) return tlm::TLM_ACCEPTED;  // END_RESP
    requests.push_back(&gp);
    begin_times.push_back(sc_core::sc_time_stamp());
    if (requests.size() == 2) return tlm::TLM_ACCEPTED;  // END_REQ comes later
    phase = tlm::END_REQ;
    return tlm::TLM_UPDATED;
  }
  void script() {
    wait(10, sc_core::SC_NS);
    send(*requests.at(0), tlm::BEGIN_RESP);  // the first one's response, the second still waiting
    wait(40, sc_core::SC_NS);
    send(*requests.at(1), tlm::END_REQ);
  }
  void send(tlm::tlm_generic_payload& gp, tlm::tlm_phase phase) {
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    socket->nb_transport_bw(gp, phase, delay);
  }
};
}  // namespace

TEST(TrafficGenerator, AResponseToAnEarlierRequestDoesNotEndThePendingRequest) {
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::TrafficConfig t = generator("g");
  t.outstanding = 4;
  vp::TrafficGenerator g("g", t, 1, stats, tracer);
  SlowSecondRequestTarget target("target");
  g.socket.bind(target.socket);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_US));
  // Request exclusion: the third BEGIN_REQ waits for the second's END_REQ at
  // 50 ns, not for the first's response at 10 ns.
  ASSERT_GE(target.begin_times.size(), 3u);
  EXPECT_EQ(target.begin_times[0], sc_core::SC_ZERO_TIME);
  EXPECT_EQ(target.begin_times[1], sc_core::SC_ZERO_TIME);
  EXPECT_EQ(target.begin_times[2], sc_core::sc_time(50, sc_core::SC_NS));
}
