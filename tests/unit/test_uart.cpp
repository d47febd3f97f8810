// The UART (vp/periph/uart): its register table, and the console it makes of
// the bytes the firmware writes.
#include <gtest/gtest.h>

#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/periph/uart/regs.h"
#include "vp/periph/uart/uart.h"

using Bench = test::DeviceBench<vp::Uart>;

TEST(Uart, RegistersFollowTheirTable) {
  Bench b("uart", false);
  test::expect_register_table_behaviour(b.device, b.cpu);
}

TEST(Uart, EveryByteWrittenToTheFifoGoesToTheConsoleButCarriageReturns) {
  Bench b("uart", false);
  for (const char c : std::string("ok\r\n"))
    b.cpu.write(UART_FIFO, 0x100u | static_cast<uint8_t>(c));
  EXPECT_EQ(b.device.text(), "ok\n");  // the low byte only; '\r' dropped
  EXPECT_EQ(b.shared.stats.to_json()["uart"]["bytes"], 4);
  EXPECT_EQ(b.cpu.read(UART_SR) & UART_SR_TXFULL, 0u);  // never full
  EXPECT_EQ(b.cpu.read(UART_FIFO), 0u);
}
