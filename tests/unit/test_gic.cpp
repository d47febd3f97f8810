// GIC-lite (vp/periph/gic): its register table, priorities, preemption,
// acknowledge and end of interrupt, and a debugger's read of ACK.
// sc_spawn (the raising processes) needs the dynamic-process API.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include <gtest/gtest.h>

#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/periph/gic/gic.h"
#include "vp/periph/gic/regs.h"

namespace {
struct Bench : test::DeviceBench<vp::GicLite> {
  vp::GicLite& gic = device;
  Bench() : DeviceBench("gic") {}
  bool irq() {
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // let the signal settle
    return gic.cpu_irq.read();
  }
};
}  // namespace

TEST(Gic, RegistersFollowTheirTable) {
  Bench b;
  test::expect_register_table_behaviour(b.gic, b.cpu);
}

TEST(Gic, TheMostUrgentEnabledInputInterruptsAndAMoreUrgentOnePreemptsItsHandler) {
  Bench b;
  b.cpu.write(GIC_PRIORITY(4), 0x80);
  b.cpu.write(GIC_PRIORITY(7), 0x40);  // more urgent
  b.cpu.write(GIC_ENABLE_SET, (1u << 4) | (1u << 7));
  b.gic.raise(4);
  EXPECT_FALSE(b.irq());  // delivery off
  b.cpu.write(GIC_CTRL, 1);
  EXPECT_TRUE(b.irq());
  EXPECT_EQ(b.cpu.read(GIC_ACK), 4u);
  EXPECT_EQ(b.cpu.read(GIC_ACTIVE), 1u << 4);
  EXPECT_FALSE(b.irq());  // 4 is active: nothing else pending
  b.gic.raise(7);
  EXPECT_TRUE(b.irq());  // 0x40 < 0x80: preempts
  EXPECT_EQ(b.cpu.read(GIC_ACK), 7u);
  b.gic.raise(4);
  EXPECT_FALSE(b.irq());  // 4 again pending, but not more urgent than the running 7
  b.cpu.write(GIC_EOI, 7);
  EXPECT_FALSE(b.irq());  // 4 is still active
  b.cpu.write(GIC_EOI, 4);
  EXPECT_TRUE(b.irq());  // its second edge
  b.cpu.write(GIC_ENABLE_CLR, 1u << 4);
  EXPECT_FALSE(b.irq());
  EXPECT_EQ(b.cpu.read(GIC_ACK), GIC_SPURIOUS);
}

TEST(Gic, ADebuggerReadingAckAcknowledgesNothing) {
  Bench b;
  b.cpu.write(GIC_CTRL, 1);
  b.cpu.write(GIC_ENABLE_SET, 1u << 5);
  b.cpu.write(GIC_SET_PENDING, 1u << 5);
  uint32_t v = 0;
  ASSERT_EQ(b.cpu.debug_read(GIC_ACK, &v), 4u);
  EXPECT_EQ(v, 5u);                             // what a read would return...
  EXPECT_EQ(b.cpu.read(GIC_PENDING), 1u << 5);  // ...without taking it
  EXPECT_EQ(b.cpu.read(GIC_ACTIVE), 0u);
  EXPECT_TRUE(b.irq());
  EXPECT_EQ(b.cpu.read(GIC_ACK), 5u);  // the bus read does
  EXPECT_EQ(b.cpu.read(GIC_PENDING), 0u);
}

TEST(Gic, AnInputOfTheRunningPriorityWaitsForTheEndOfTheInterrupt) {
  // Preemption needs a strictly more urgent priority: an equal one waits.
  Bench b;
  b.cpu.write(GIC_PRIORITY(2), 0x60);
  b.cpu.write(GIC_PRIORITY(3), 0x60);
  b.cpu.write(GIC_ENABLE_SET, (1u << 2) | (1u << 3));
  b.cpu.write(GIC_CTRL, 1);
  b.gic.raise(2);
  EXPECT_EQ(b.cpu.read(GIC_ACK), 2u);
  b.gic.raise(3);
  EXPECT_FALSE(b.irq());
  EXPECT_EQ(b.cpu.read(GIC_ACK), GIC_SPURIOUS);
  b.cpu.write(GIC_EOI, 2);
  EXPECT_TRUE(b.irq());
  EXPECT_EQ(b.cpu.read(GIC_ACK), 3u);
}

TEST(Gic, TwoPeripheralsRaisingInTheSameDeltaBothInterrupt) {
  // The correlator's DONE and the VDMA's frame completion on the same
  // picosecond, from two processes: if each wrote the IRQ line itself, the
  // kernel would stop ("sc_signal<T> cannot have more than one driver").
  Bench b;
  b.cpu.write(GIC_ENABLE_SET, (1u << 1) | (1u << 2));
  b.cpu.write(GIC_CTRL, 1);
  const sc_core::sc_time at = sc_core::sc_time_stamp() + sc_core::sc_time(10, sc_core::SC_NS);
  auto raiser = [&b, at](unsigned input) {
    return [&b, at, input] {
      sc_core::wait(at - sc_core::sc_time_stamp());
      b.gic.raise(input);
    };
  };
  sc_core::sc_spawn(raiser(1), "raise_vdma");
  sc_core::sc_spawn(raiser(2), "raise_correlator");
  sc_core::sc_start(sc_core::sc_time(20, sc_core::SC_NS));
  EXPECT_TRUE(b.gic.cpu_irq.read());
  EXPECT_EQ(b.cpu.read(GIC_PENDING), (1u << 1) | (1u << 2));
  EXPECT_EQ(b.cpu.read(GIC_ACK), 1u);  // equal priorities: the lower number first
  b.cpu.write(GIC_EOI, 1);
  EXPECT_TRUE(b.irq());
  EXPECT_EQ(b.cpu.read(GIC_ACK), 2u);
  EXPECT_FALSE(b.irq());
}
