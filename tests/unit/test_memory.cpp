// The fixed-latency DDR model: exact response times from its clock, latency
// and width, data-bus queueing, storage semantics, debug and DMI access.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "model_fixtures.h"
#include "vp/bus/transaction_timing.h"
#include "vp/mem/fixed_latency_memory.h"

using sc_core::sc_time;
using vp::ps_time;

namespace {

struct MemoryBench {
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::DdrConfig config;
  std::unique_ptr<vp::FixedLatencyMemory> memory;
  std::unique_ptr<test::TestInitiator> cpu;

  explicit MemoryBench(vp::DdrConfig c = {}) : config(c) {
    config.size = vp::ByteSize{1 << 20};
    memory = std::make_unique<vp::FixedLatencyMemory>("ddr", config, stats, "ddr", tracer,
                                                      vp::Duration::from_us(1));
    cpu = std::make_unique<test::TestInitiator>("cpu");
    cpu->socket.bind(memory->socket);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // elaborate
  }
};

}  // namespace

// Defaults: DDR3-1066, tCK = 1.875 ns, 32 bits x 2 transfers = 8 bytes/clock,
// read latency 14 clocks, write latency 13 clocks.
TEST(FixedLatencyMemory, ReadTakesLatencyPlusBeatsFromTheAcceptingEdge) {
  MemoryBench b;
  uint8_t data[32];
  tlm::tlm_response_status status;
  // Accepted at edge 0, data from edge 14 for 32/8 = 4 beats: done at edge 18.
  EXPECT_EQ(b.cpu->access(tlm::TLM_READ_COMMAND, 0x100, data, 32, &status), ps_time(18 * 1875));
  EXPECT_EQ(status, tlm::TLM_OK_RESPONSE);
}

TEST(FixedLatencyMemory, SecondAccessWaitsForTheDataBus) {
  MemoryBench b;
  uint8_t data[128];
  vp::TransactionTiming first, second, third;
  b.cpu->access(tlm::TLM_READ_COMMAND, 0, data, 32, nullptr, sc_core::SC_ZERO_TIME, &first);
  // Same arrival: data ready at edge 14 but the bus is busy until edge 18.
  EXPECT_EQ(
      b.cpu->access(tlm::TLM_READ_COMMAND, 64, data, 32, nullptr, sc_core::SC_ZERO_TIME, &second),
      ps_time(22 * 1875));
  EXPECT_EQ(first.wait, sc_core::SC_ZERO_TIME);
  EXPECT_EQ(second.wait, ps_time(4 * 1875));
  // A write arriving at 1 ns is accepted at edge 1, ready at 1 + 13 = 14,
  // starts when the bus frees at 22 and moves 128/8 = 16 beats: edge 38.
  EXPECT_EQ(b.cpu->access(tlm::TLM_WRITE_COMMAND, 128, data, 128, nullptr, ps_time(1000), &third),
            ps_time(38 * 1875));
  EXPECT_EQ(third.wait, ps_time(8 * 1875));

  const nlohmann::json j = b.stats.to_json();
  EXPECT_EQ(j["ddr"]["bytes"], 192);
  EXPECT_EQ(j["ddr"]["reads"], 2);
  EXPECT_EQ(j["ddr"]["writes"], 1);
  EXPECT_EQ(j["ddr"]["busy_cycles"], 24);
  EXPECT_TRUE(j["ddr"]["row_hit_rate"].is_null());
}

TEST(FixedLatencyMemory, WiderInterfaceNeedsFewerBeats) {
  vp::DdrConfig c;
  c.width_bits = 64;
  c.transfers_per_clock = 1;
  c.read_latency_cycles = 2;
  MemoryBench b(c);
  uint8_t data[20];
  // ceil(20 / 8) = 3 beats after 2 clocks of latency.
  EXPECT_EQ(b.cpu->access(tlm::TLM_READ_COMMAND, 0, data, 20), ps_time(5 * 1875));
}

TEST(FixedLatencyMemory, StoresDataWithByteEnablesAndServesDebugAndDmi) {
  MemoryBench b;
  uint8_t pattern[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  b.cpu->access(tlm::TLM_WRITE_COMMAND, 0x40, pattern, 8);

  // Byte-enabled write: only bytes 1 and 3 change.
  tlm::tlm_generic_payload gp;
  uint8_t update[4] = {0xAA, 0xBB, 0xCC, 0xDD};
  uint8_t enables[4] = {TLM_BYTE_DISABLED, TLM_BYTE_ENABLED, TLM_BYTE_DISABLED, TLM_BYTE_ENABLED};
  gp.set_command(tlm::TLM_WRITE_COMMAND);
  gp.set_address(0x40);
  gp.set_data_ptr(update);
  gp.set_data_length(4);
  gp.set_streaming_width(4);
  gp.set_byte_enable_ptr(enables);
  gp.set_byte_enable_length(4);
  sc_time delay = sc_core::SC_ZERO_TIME;
  b.cpu->socket->b_transport(gp, delay);
  ASSERT_TRUE(gp.is_response_ok());

  uint8_t back[8] = {};
  b.cpu->access(tlm::TLM_READ_COMMAND, 0x40, back, 8);
  const uint8_t expected[8] = {1, 0xBB, 3, 0xDD, 5, 6, 7, 8};
  EXPECT_EQ(0, std::memcmp(back, expected, 8));

  // Debug reads see the same bytes and take no time.
  uint8_t dbg[8] = {};
  tlm::tlm_generic_payload d;
  d.set_command(tlm::TLM_READ_COMMAND);
  d.set_address(0x40);
  d.set_data_ptr(dbg);
  d.set_data_length(8);
  EXPECT_EQ(b.cpu->socket->transport_dbg(d), 8u);
  EXPECT_EQ(0, std::memcmp(dbg, expected, 8));

  // DMI covers the whole memory and points at the same storage.
  tlm::tlm_dmi dmi;
  tlm::tlm_generic_payload q;
  q.set_address(0);
  ASSERT_TRUE(b.cpu->socket->get_direct_mem_ptr(q, dmi));
  EXPECT_TRUE(dmi.is_read_write_allowed());
  EXPECT_EQ(dmi.get_start_address(), 0u);
  EXPECT_EQ(dmi.get_end_address(), (1u << 20) - 1);
  EXPECT_EQ(dmi.get_dmi_ptr()[0x41], 0xBB);
  EXPECT_EQ(dmi.get_read_latency(), ps_time(15 * 1875));
}

TEST(FixedLatencyMemory, AccessBeyondTheEndIsAnAddressError) {
  MemoryBench b;
  uint8_t data[16];
  tlm::tlm_response_status status;
  b.cpu->access(tlm::TLM_READ_COMMAND, (1u << 20) - 8, data, 16, &status);
  EXPECT_EQ(status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(b.stats.to_json()["ddr"]["errors"], 1);
  EXPECT_EQ(b.stats.to_json()["ddr"]["bytes"], 0);
}

TEST(HostMemory, LoadsAFileAndRejectsOneThatDoesNotFit) {
  const std::string path = (std::filesystem::temp_directory_path() / "slamvp-preload.bin").string();
  std::ofstream(path, std::ios::binary) << "ABCD";
  vp::HostMemory m(4096);
  EXPECT_EQ(m.load_file(path, 100), 4u);
  EXPECT_EQ(m.data()[100], 'A');
  EXPECT_EQ(m.data()[103], 'D');
  EXPECT_THROW(m.load_file(path, 4094), std::runtime_error);
  EXPECT_THROW(m.load_file(path + ".missing", 0), std::runtime_error);
}
