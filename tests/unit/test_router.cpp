#include <gtest/gtest.h>

#include "model_fixtures.h"
#include "vp/bus/router.h"
#include "vp/mem/fixed_latency_memory.h"

using vp::ps_time;

namespace {
struct RouterBench {
  vp::Router router{"bus"};
  test::RecordingTarget a{"a"};
  test::RecordingTarget b{"b"};
  test::RegisterPort cpu{"cpu"};
  RouterBench() {
    router.attach(a.socket, 0x10000000, 0x1000, "a");
    router.attach(b.socket, 0x20000000, 0x100, "b");
    router.reserve(0x40000000, 0x10000, "vdma", "not enabled in this scenario");
    cpu.socket.bind(router.target_socket);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
  }
  tlm::tlm_response_status access(tlm::tlm_command command, uint64_t address, unsigned length) {
    uint32_t data = 0;
    return cpu.access(command, address, data, length);
  }
};
}  // namespace

TEST(Router, RoutesByAddressWithTargetRelativeOffsets) {
  RouterBench r;
  EXPECT_EQ(r.access(tlm::TLM_READ_COMMAND, 0x10000010, 4), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.access(tlm::TLM_WRITE_COMMAND, 0x200000fc, 4), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.a.addresses, std::vector<uint64_t>{0x10});
  EXPECT_EQ(r.b.addresses, std::vector<uint64_t>{0xfc});
}

TEST(Router, UnmappedOrStraddlingAccessIsADecodeError) {
  RouterBench r;
  EXPECT_EQ(r.access(tlm::TLM_READ_COMMAND, 0x30000000, 4), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  // Runs past b's end.
  EXPECT_EQ(r.access(tlm::TLM_READ_COMMAND, 0x200000fc, 8), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_TRUE(r.a.addresses.empty());
  EXPECT_TRUE(r.b.addresses.empty());
}

TEST(Router, AWindowWithNothingBoundIsADecodeErrorThatNamesIt) {
  RouterBench r;
  EXPECT_EQ(r.access(tlm::TLM_WRITE_COMMAND, 0x40000030, 4), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(r.cpu.reason, "no vdma at 0x40000000 in this platform (not enabled in this scenario)");
  uint32_t v = 0;
  EXPECT_EQ(r.cpu.debug_read(0x40000030, &v), 0u);  // nothing there for a debugger either
}

TEST(Router, OverlappingRangesAreRejected) {
  vp::Router router("bus");
  router.map(0, 0x1000, 0x1000, "first");
  EXPECT_THROW(router.map(1, 0x1800, 0x100, "second"), std::invalid_argument);
  EXPECT_NO_THROW(router.map(1, 0x2000, 0x100, "third"));
}

TEST(Router, DmiRangesAreTranslatedToGlobalAddresses) {
  vp::Router router("bus");
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::DdrConfig c;
  c.size = vp::ByteSize{0x10000};
  vp::FixedLatencyMemory mem("ddr", c, stats, "ddr", tracer, vp::Duration::from_us(1));
  test::TestInitiator cpu("cpu");
  router.initiator_socket.bind(mem.socket);
  cpu.socket.bind(router.target_socket);
  router.map(0, 0x40000000, 0x10000, "ddr");
  sc_core::sc_start(sc_core::SC_ZERO_TIME);

  tlm::tlm_generic_payload gp;
  gp.set_address(0x40000100);
  tlm::tlm_dmi dmi;
  ASSERT_TRUE(cpu.socket->get_direct_mem_ptr(gp, dmi));
  EXPECT_EQ(dmi.get_start_address(), 0x40000000u);
  EXPECT_EQ(dmi.get_end_address(), 0x4000ffffu);
  EXPECT_EQ(dmi.get_dmi_ptr(), mem.storage().data());
  EXPECT_EQ(gp.get_address(), 0x40000100u);  // restored for the initiator
}
