// The global timer (vp/periph/timer): its register table, the counter at the
// reader's local time, the prescaler, and comparator interrupts at the exact
// PERIPHCLK edge.
#include <gtest/gtest.h>

#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/periph/timer/global_timer.h"
#include "vp/periph/timer/regs.h"

namespace {
constexpr uint64_t kPeriphHz = 100'000'000;  // 10 ns a tick
struct Bench : test::DeviceBench<vp::GlobalTimer> {
  vp::GlobalTimer& timer = device;
  std::vector<sc_core::sc_time> interrupts;
  Bench() : DeviceBench("timer", vp::Frequency{kPeriphHz}) {
    timer.irq.connect([this] { interrupts.push_back(sc_core::sc_time_stamp()); });
  }
};
}  // namespace

using test::ns;

TEST(GlobalTimer, RegistersFollowTheirTable) {
  Bench b;
  test::expect_register_table_behaviour(b.timer, b.cpu);
}

TEST(GlobalTimer, CountsPeriphclkEdgesOverThePrescalerAtTheReadersLocalTime) {
  Bench b;
  b.cpu.write(GTIMER_CONTROL,
              GTIMER_CONTROL_ENABLE | (3u << 8));  // prescaler 3: a count per 4 ticks
  sc_core::sc_start(ns(400));
  EXPECT_EQ(b.cpu.read(GTIMER_COUNTER_LO), 10u);          // 40 edges / 4
  EXPECT_EQ(b.cpu.read(GTIMER_COUNTER_LO, ns(80)), 12u);  // 80 ns ahead: 8 edges more
  b.cpu.write(GTIMER_CONTROL, 0);                         // stop: the count holds
  sc_core::sc_start(ns(1000));
  EXPECT_EQ(b.cpu.read(GTIMER_COUNTER_LO), 10u);
  EXPECT_EQ(b.cpu.read(GTIMER_COUNTER_HI), 0u);
}

TEST(GlobalTimer, TheComparatorInterruptsAtItsEdgeAndAutoIncrementRepeatsIt) {
  Bench b;
  b.cpu.write(GTIMER_COMPARE_LO, 25);
  b.cpu.write(GTIMER_AUTO_INC, 10);
  b.cpu.write(GTIMER_CONTROL, GTIMER_CONTROL_ENABLE | GTIMER_CONTROL_COMP_ENABLE |
                                  GTIMER_CONTROL_IRQ_ENABLE | GTIMER_CONTROL_AUTO_INC);
  sc_core::sc_start(ns(500));
  // Counting from edge 0: the counter reaches 25, 35, 45 at 250, 350, 450 ns.
  ASSERT_EQ(b.interrupts.size(), 3u);
  EXPECT_EQ(b.interrupts[0], ns(250));
  EXPECT_EQ(b.interrupts[1], ns(350));
  EXPECT_EQ(b.interrupts[2], ns(450));
  EXPECT_EQ(b.cpu.read(GTIMER_STATUS), 1u);
  b.cpu.write(GTIMER_STATUS, 1);  // write 1 to clear
  EXPECT_EQ(b.cpu.read(GTIMER_STATUS), 0u);
  EXPECT_EQ(b.cpu.read(GTIMER_COMPARE_LO), 55u);
}
