// The register bank's rules on a table of every kind (vp/bus/register_bank.h),
// independent of any device.
#include <gtest/gtest.h>

#include "tests/support/device_bench.h"
#include "vp/bus/register_bank.h"

namespace {

#define TEST_REGISTERS(R)                                                \
  R(CONTROL, 0x00, 1, 0, RW, 0x5, 0x0000FF0Fu, "control")                \
  R(STATUS, 0x04, 1, 0, W1C, 0, 0x3u, "status: bits 0, 1 write-1-clear") \
  R(EVENTS, 0x08, 1, 0, RC, 0, 0xF0u, "events: bits 7:4 clear on read")  \
  R(ID, 0x0C, 1, 0, RO, 0x1D, 0, "id")                                   \
  R(KICK, 0x10, 1, 0, WO, 0, 0xFFFFFFFFu, "kick")                        \
  R(SLOT, 0x40, 4, 8, RW, 0, 0xFFFFFFFFu, "slots 8 bytes apart")
constexpr vp::RegisterInfo kTable[] = {TEST_REGISTERS(SLAMVP_REGISTER)};

struct Widget : vp::Device {
  std::vector<uint32_t> kicks;
  std::vector<unsigned> slot_writes;
  Widget(sc_core::sc_module_name n, const vp::Services& s) : Device(n, s, kTable) {
    regs_.on_write(0x10, [this](const vp::RegisterEvent& e) { kicks.push_back(e.data); });
    regs_.on_write(0x40, [this](const vp::RegisterEvent& e) { slot_writes.push_back(e.index); });
  }
  vp::RegisterBank& bank() { return regs_; }
};

using Bench = test::DeviceBench<Widget>;

}  // namespace

TEST(RegisterBank, EveryAccessKindFollowsItsRule) {
  Bench b("widget");
  vp::RegisterBank& bank = b.device.bank();
  // RW: only the mask's bits change.
  b.cpu.write(0x00, 0xFFFFFFFFu);
  EXPECT_EQ(b.cpu.read(0x00), 0x0000FF0Fu);
  // W1C: ones clear the mask's bits; other bits are the hardware's.
  bank.set(0x04, 0xF3u);
  b.cpu.write(0x04, 0x1u);
  EXPECT_EQ(b.cpu.read(0x04), 0xF2u);
  b.cpu.write(0x04, 0xFFu);
  EXPECT_EQ(b.cpu.read(0x04), 0xF0u);
  // RC: a bus read returns the value, then clears the mask's bits; a debug read does not.
  bank.set(0x08, 0xABu);
  uint32_t v = 0;
  ASSERT_EQ(b.cpu.debug_read(0x08, &v), 4u);
  EXPECT_EQ(v, 0xABu);
  EXPECT_EQ(b.cpu.read(0x08), 0xABu);
  EXPECT_EQ(b.cpu.read(0x08), 0x0Bu);
  // WO: the write reaches the device; a read is refused.
  b.cpu.write(0x10, 42);
  EXPECT_EQ(b.device.kicks, std::vector<uint32_t>{42});
  EXPECT_EQ(b.cpu.access(tlm::TLM_READ_COMMAND, 0x10, v), tlm::TLM_COMMAND_ERROR_RESPONSE);
  // RO: a write is refused and changes nothing.
  v = 7;
  EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, 0x0C, v), tlm::TLM_COMMAND_ERROR_RESPONSE);
  EXPECT_EQ(b.cpu.read(0x0C), 0x1Du);
}

TEST(RegisterBank, ArraysDecodeEachElementAndLeaveTheGapsUnmapped) {
  Bench b("widget");
  b.cpu.write(0x40 + 8 * 3, 0x33);
  b.cpu.write(0x40 + 8 * 1, 0x11);
  EXPECT_EQ(b.device.slot_writes, (std::vector<unsigned>{3, 1}));
  EXPECT_EQ(b.device.bank().name_at(0x58), "SLOT[3]");
  uint32_t v = 0;
  EXPECT_EQ(b.cpu.access(tlm::TLM_READ_COMMAND, 0x44, v), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(b.cpu.access(tlm::TLM_READ_COMMAND, 0x60, v), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  uint32_t block[4] = {};
  EXPECT_EQ(b.cpu.debug_read(0x00, block, 4), 16u);  // CONTROL..ID: contiguous
  EXPECT_EQ(block[0], 0x5u);
  EXPECT_EQ(block[3], 0x1Du);
  EXPECT_EQ(b.cpu.debug_read(0x40, block, 2), 0u);  // SLOT[0] and a gap
}

TEST(RegisterBank, ByteEnablesWriteAndReadOnlyTheEnabledBytes) {
  Bench b("widget");
  const uint8_t low_and_high[4] = {0xFF, 0, 0, 0xFF};
  uint32_t v = 0xAABBCCDDu;
  EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, 0x40, v, 4, low_and_high), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(b.cpu.read(0x40), 0xAA0000DDu);
  v = 0x11111111u;
  EXPECT_EQ(b.cpu.access(tlm::TLM_READ_COMMAND, 0x40, v, 4, low_and_high), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(v, 0xAA1111DDu);  // the disabled bytes of the buffer untouched
}

TEST(RegisterBank, ResetRestoresTheTablesAndTheScenariosResetValues) {
  Bench b("widget");
  vp::RegisterBank& bank = b.device.bank();
  bank.set_reset_value(0x40 + 8, 0x99);
  b.cpu.write(0x00, 0);
  b.cpu.write(0x48, 1);
  bank.reset();
  EXPECT_EQ(b.cpu.read(0x00), 0x5u);
  EXPECT_EQ(b.cpu.read(0x48), 0x99u);
}

TEST(RegisterBank, ATableWhoseRegistersOverlapIsRefused) {
  constexpr vp::RegisterInfo overlapping[] = {{"A", 0x00, 4, 4, vp::RegisterAccess::RW, 0, 0, ""},
                                              {"B", 0x08, 1, 0, vp::RegisterAccess::RW, 0, 0, ""}};
  EXPECT_THROW(vp::RegisterBank("bad", overlapping, 2), std::logic_error);
}
