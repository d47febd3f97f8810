// The interconnect's own rules: LT initiators, debug and DMI through it,
// burst splitting, and a port's outstanding limit.
#include <gtest/gtest.h>

#include "model_fixtures.h"
#include "vp/bus/axi.h"
#include "vp/bus/interconnect.h"
#include "vp/bus/protocol_checker.h"
#include "vp/mem/ddr3_controller.h"
#include "vp/scenario/scenario.h"
#include "vp/traffic/traffic_generator.h"

using vp::ps_time;

namespace {

struct Bench {
  vp::Scenario s;
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  std::unique_ptr<vp::Interconnect> bus;
  std::unique_ptr<vp::Ddr3Controller> ddr;
  std::vector<std::unique_ptr<vp::ProtocolChecker>> checkers;
  Bench() {
    s.platform.ddr.size = vp::ByteSize{16 << 20};
    bus = std::make_unique<vp::Interconnect>("bus", s.platform.bus, s.platform.ddr, stats, tracer,
                                             vp::Duration::from_us(1));
    ddr = std::make_unique<vp::Ddr3Controller>("ddr", s.platform.ddr, stats, tracer,
                                               vp::Duration::from_us(1));
    for (size_t i = 0; i < bus->ddr_sockets.size(); ++i) {
      // Every piece that reaches the DDR must be a legal AXI3 burst.
      checkers.push_back(std::make_unique<vp::ProtocolChecker>(
          ("check" + std::to_string(i)).c_str(), 8, 16, vp::ProtocolChecker::Mode::Record));
      bus->ddr_sockets[i]->bind(checkers.back()->target_socket);
      checkers.back()->initiator_socket.bind(ddr->socket);
    }
  }
  size_t violations() const {
    size_t n = 0;
    for (const auto& c : checkers) n += c->violations().size();
    return n;
  }
};

struct LtMaster : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<LtMaster> socket;
  std::vector<uint8_t> read_back;
  sc_core::sc_time write_latency, read_latency;
  tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
  explicit LtMaster(sc_core::sc_module_name n) : sc_module(n), socket("socket") {
    SC_HAS_PROCESS(LtMaster);
    SC_THREAD(run);
  }
  void run() {
    std::vector<uint8_t> data(300);
    for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i * 7);
    tlm::tlm_generic_payload gp;
    // 300 bytes at 0xF80: crosses 4 KiB and needs more than 16 beats of 8 bytes.
    gp.set_command(tlm::TLM_WRITE_COMMAND);
    gp.set_address(0xf80);
    gp.set_data_ptr(data.data());
    gp.set_data_length(300);
    gp.set_streaming_width(300);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_core::sc_time start = sc_core::sc_time_stamp(), delay = sc_core::SC_ZERO_TIME;
    socket->b_transport(gp, delay);
    write_latency = sc_core::sc_time_stamp() + delay - start;
    read_back.assign(300, 0);
    gp.set_command(tlm::TLM_READ_COMMAND);
    gp.set_data_ptr(read_back.data());
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    start = sc_core::sc_time_stamp();
    delay = sc_core::SC_ZERO_TIME;
    socket->b_transport(gp, delay);
    read_latency = sc_core::sc_time_stamp() + delay - start;
    status = gp.get_response_status();
  }
};

}  // namespace

TEST(Interconnect, SplitsLongAndPageCrossingBurstsForLtInitiators) {
  // 300 bytes from 0xF80: 128 bytes to the 4 KiB boundary, then 128 + 44.
  const auto pieces = vp::split_incr_burst(0xf80, 300, 8, 16);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].address, 0xf80u);
  EXPECT_EQ(pieces[0].bytes, 128u);
  EXPECT_EQ(pieces[1].address, 0x1000u);
  EXPECT_EQ(pieces[1].bytes, 128u);
  EXPECT_EQ(pieces[2].bytes, 44u);

  Bench b;
  LtMaster cpu("cpu");
  b.bus->attach(cpu.socket, "cpu");
  sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_US));
  EXPECT_EQ(cpu.status, tlm::TLM_OK_RESPONSE);
  for (size_t i = 0; i < 300; ++i) ASSERT_EQ(cpu.read_back[i], static_cast<uint8_t>(i * 7)) << i;
  EXPECT_GT(cpu.read_latency, sc_core::SC_ZERO_TIME);
  EXPECT_EQ(b.violations(), 0u) << b.checkers[0]->violations().size();
  // Three pieces each way reached the DDR.
  const nlohmann::json j = b.stats.to_json();
  EXPECT_EQ(j["ddr"]["ports"]["cpu"]["write"]["transactions"], 3);
  EXPECT_EQ(j["ddr"]["ports"]["cpu"]["read"]["transactions"], 3);
}

TEST(Interconnect, DebugAndDmiReachTheDdrStorageAtGlobalAddresses) {
  Bench b;
  test::TestInitiator dbg("debugger");
  b.bus->attach(dbg.socket, "gp0");
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  b.ddr->storage().data()[0x1234] = 0x5a;
  uint8_t byte = 0;
  tlm::tlm_generic_payload gp;
  gp.set_command(tlm::TLM_READ_COMMAND);
  gp.set_address(0x1234);
  gp.set_data_ptr(&byte);
  gp.set_data_length(1);
  EXPECT_EQ(dbg.socket->transport_dbg(gp), 1u);
  EXPECT_EQ(byte, 0x5a);
  tlm::tlm_dmi dmi;
  ASSERT_TRUE(dbg.socket->get_direct_mem_ptr(gp, dmi));
  EXPECT_EQ(dmi.get_start_address(), 0u);
  EXPECT_EQ(dmi.get_end_address(), (16u << 20) - 1);
  EXPECT_EQ(dmi.get_dmi_ptr()[0x1234], 0x5a);
}

TEST(Interconnect, APortHoldsBackRequestsBeyondItsOutstandingLimit) {
  // hp0 admits 2 reads in flight and its master would keep 8; hp2 admits 8
  // and its master keeps 2. Both must carry the same traffic.
  vp::Scenario s;
  s.platform.ddr.size = vp::ByteSize{16 << 20};
  s.platform.bus.ports[0].read_outstanding = 2;  // hp0
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::Interconnect bus("bus", s.platform.bus, s.platform.ddr, stats, tracer,
                       vp::Duration::from_us(1));
  vp::Ddr3Controller ddr("ddr", s.platform.ddr, stats, tracer, vp::Duration::from_us(1));
  for (auto& socket : bus.ddr_sockets) socket->bind(ddr.socket);
  auto config = [](const char* name, const char* port, uint64_t base, uint64_t outstanding) {
    vp::TrafficConfig t;
    t.name = name;
    t.port = port;
    t.base = base;
    t.size = vp::ByteSize{1 << 20};
    t.burst_bytes = vp::ByteSize{64};
    t.outstanding = outstanding;
    return t;
  };
  vp::TrafficGenerator limited("limited", config("limited", "hp0", 0x000000, 8), 1, stats, tracer,
                               8);
  vp::TrafficGenerator modest("modest", config("modest", "hp2", 0x400000, 2), 1, stats, tracer, 8);
  bus.attach(limited.socket, "hp0");
  bus.attach(modest.socket, "hp2");
  sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_US));
  const nlohmann::json m = stats.to_json()["bus"]["masters"];
  const double a = m["limited"]["transactions"], b = m["modest"]["transactions"];
  EXPECT_NEAR(a, b, 0.02 * b);
  // ...and well below what 8 in flight would carry on a free port.
  const double port_limit_transactions = 100e-6 * 150e6 / 8;  // one 64-byte read per 8 beats
  EXPECT_LT(a, 0.9 * port_limit_transactions);
}

namespace {
// A DDR-side target that answers every BEGIN_REQ on the return path
// (TLM_UPDATED with BEGIN_RESP) and counts the END_RESPs it is sent.
struct ReturnPathTarget : sc_core::sc_module {
  tlm_utils::simple_target_socket<ReturnPathTarget> socket;
  unsigned requests = 0, end_responses = 0;
  explicit ReturnPathTarget(sc_core::sc_module_name n) : sc_module(n), socket("socket") {
    socket.register_nb_transport_fw(this, &ReturnPathTarget::nb_transport_fw);
  }
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay) {
    if (phase == tlm::END_RESP) {
      ++end_responses;
      return tlm::TLM_COMPLETED;
    }
    ++requests;
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    phase = tlm::BEGIN_RESP;
    delay += sc_core::sc_time(10, sc_core::SC_NS);
    return tlm::TLM_UPDATED;
  }
};
}  // namespace

TEST(Interconnect, EndsAResponseGivenOnTheReturnPathWithEndResp) {
  vp::Scenario s;
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::Interconnect bus("bus", s.platform.bus, s.platform.ddr, stats, tracer,
                       vp::Duration::from_us(1));
  std::vector<std::unique_ptr<ReturnPathTarget>> ddr;  // one per DDR port
  std::vector<std::unique_ptr<vp::ProtocolChecker>> checkers;
  for (size_t i = 0; i < bus.ddr_sockets.size(); ++i) {
    ddr.push_back(std::make_unique<ReturnPathTarget>(("ddr" + std::to_string(i)).c_str()));
    checkers.push_back(std::make_unique<vp::ProtocolChecker>(
        ("check" + std::to_string(i)).c_str(), 8, 16, vp::ProtocolChecker::Mode::Record));
    bus.ddr_sockets[i]->bind(checkers.back()->target_socket);
    checkers.back()->initiator_socket.bind(ddr.back()->socket);
  }
  LtMaster cpu("cpu");  // 300 bytes written, then read: three pieces each way
  bus.attach(cpu.socket, "cpu");
  sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_US));
  EXPECT_EQ(cpu.status, tlm::TLM_OK_RESPONSE);
  unsigned requests = 0, end_responses = 0;
  for (const auto& d : ddr) {
    requests += d->requests;
    end_responses += d->end_responses;
  }
  EXPECT_EQ(requests, 6u);
  EXPECT_EQ(end_responses,
            6u);  // each piece's response ended before the piece went back to the pool
  for (const auto& c : checkers) EXPECT_TRUE(c->violations().empty()) << c->violations()[0].what;
}

namespace {
// Issues a read, a write and a read of the same 32 bytes without waiting for
// responses (3 in flight), straight into the DDR controller (one socket, so
// they arrive in that order; through the interconnect AXI's read and write
// channels would not keep it): the younger read must return what the older
// write wrote, whatever order the scheduler would like best.
struct HazardMaster : sc_core::sc_module {
  vp::StatsRegistry& stats;
  vp::AxiMasterPort port;
  std::vector<uint8_t> first, last;
  explicit HazardMaster(sc_core::sc_module_name n, vp::StatsRegistry& s, vp::Tracer& t)
      : sc_module(n), stats(s), port("port", "hazard", 8, 4, s, t, "hazard"), first(32), last(32) {
    SC_HAS_PROCESS(HazardMaster);
    SC_THREAD(run);
  }
  void run() {
    std::vector<uint8_t> data(32);
    for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(0xA0 + i);
    port.read(0x2000, first.data(), 32);  // opens the row; RD -> WR turnaround after it
    port.write(0x2000, data.data(), 32);
    port.read(0x2000, last.data(), 32);  // a row hit ready before the write's WR could go
  }
};
}  // namespace

TEST(Ddr3Controller, AYoungerReadNeverPassesAnOlderWriteToTheSameBytes) {
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::DdrConfig config;
  config.size = vp::ByteSize{1 << 20};
  vp::Ddr3Controller ddr("ddr", config, stats, tracer, vp::Duration::from_us(1));
  HazardMaster m("hazard", stats, tracer);
  m.port.socket.bind(ddr.socket);
  sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_US));
  for (size_t i = 0; i < 32; ++i) {
    EXPECT_EQ(m.first[i], 0) << i;  // before the write
    EXPECT_EQ(m.last[i], static_cast<uint8_t>(0xA0 + i)) << i;
  }
}

TEST(Interconnect, ABurstAtTheTopOfTheAddressSpaceSplitsWithoutWrapping) {
  // A split that ran up to base + bytes would wrap to 0 at the top of the
  // 64-bit space and loop for ever. 200 bytes from 2^64 - 192: the last
  // page's 192 bytes (two bursts of 16 x 8 and 64), then 8 at address 0.
  const uint64_t top = ~uint64_t{0} - 191;
  const auto pieces = vp::split_incr_burst(top, 200, 8, 16);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].address, top);
  EXPECT_EQ(pieces[0].bytes, 128u);
  EXPECT_EQ(pieces[1].address, top + 128);
  EXPECT_EQ(pieces[1].bytes, 64u);
  EXPECT_EQ(pieces[2].address, 0u);
  EXPECT_EQ(pieces[2].bytes, 8u);
}

namespace {
// Takes each request at once, answers 10 ns later, and keeps its AXI attributes.
struct AttributeTarget : sc_core::sc_module {
  tlm_utils::simple_target_socket<AttributeTarget> socket{"socket"};
  std::vector<vp::AxiExtension> seen;
  explicit AttributeTarget(sc_core::sc_module_name n) : sc_module(n) {
    socket.register_nb_transport_fw(this, &AttributeTarget::nb_transport_fw);
  }
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay) {
    if (phase != tlm::BEGIN_REQ) return tlm::TLM_ACCEPTED;
    seen.push_back(*gp.get_extension<vp::AxiExtension>());
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    phase = tlm::BEGIN_RESP;
    delay = sc_core::sc_time(10, sc_core::SC_NS);
    return tlm::TLM_UPDATED;
  }
};
struct NarrowMaster : sc_core::sc_module {
  vp::AxiMasterPort port;
  uint8_t data[128] = {};
  NarrowMaster(sc_core::sc_module_name n, vp::StatsRegistry& stats, vp::Tracer& tracer)
      : sc_module(n), port("port", "narrow", 4, 1, stats, tracer, "narrow") {
    SC_HAS_PROCESS(NarrowMaster);
    SC_THREAD(run);
  }
  void run() {
    port.read(0x1000, data, 128);
    wait(sc_core::sc_time(20, sc_core::SC_NS));
    port.read(0x2002, data, 8);  // the same payload again: unaligned, 3 beats
  }
};
}  // namespace

TEST(AxiMasterPort, GivesEachTransactionTheAttributesOfItsPortsWidth) {
  // A master on a 32-bit port (GP0): 4-byte beats (AxSIZE 2) and as many as
  // the bytes need, for a reused payload too (it used to carry 8-byte beats
  // and the previous AxLEN, which the protocol checker refuses on GP0).
  test::ServiceSet shared;
  NarrowMaster master("master", shared.stats, shared.tracer);
  AttributeTarget target("target");
  master.port.socket.bind(target.socket);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_US));
  ASSERT_EQ(target.seen.size(), 2u);
  EXPECT_EQ(target.seen[0].size, 2);
  EXPECT_EQ(target.seen[0].len, 31);
  EXPECT_EQ(target.seen[1].size, 2);
  EXPECT_EQ(target.seen[1].len, 2);
}
