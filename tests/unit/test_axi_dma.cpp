// The AXI DMA's register table, S2MM's bursts and lengths from a stream the
// test fills, MM2S's stream beats (its transfers in both modes from
// firmware: tests/integration/test_dma.cpp).
// sc_spawn (a test's driver thread) needs the dynamic-process API.
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include <gtest/gtest.h>

#include "model_fixtures.h"
#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/kernel/clock.h"
#include "vp/periph/axi_dma/axi_dma.h"
#include "vp/periph/axi_dma/regs.h"

using Bench = test::EngineBench<vp::AxiDma, vp::DmaConfig>;

TEST(AxiDma, RegistersFollowTheirTable) {
  Bench b(vp::DmaConfig{}, "dma");
  // Both channels halted after reset, with scatter-gather included (the default).
  const uint32_t halted = DMA_SR_HALTED | DMA_SR_SG_INCLD;
  test::expect_register_table_behaviour(b.engine, b.cpu,
                                        {{DMA_MM2S + DMA_SR, halted}, {DMA_S2MM + DMA_SR, halted}});
}

TEST(AxiDma, ResetReturnsEveryRegisterToItsTableValue) {
  Bench b(vp::DmaConfig{}, "dma");
  test::RegisterPort& cpu = b.cpu;
  cpu.write(DMA_S2MM + DMA_ADDR, 0x1234);
  cpu.write(DMA_MM2S + DMA_CURDESC, 0x1000);
  cpu.write(DMA_MM2S + DMA_CR, DMA_CR_IOC_IRQ_EN);
  cpu.write(DMA_MM2S + DMA_CR, DMA_CR_RESET);
  EXPECT_EQ(cpu.read(DMA_S2MM + DMA_ADDR), 0u);
  EXPECT_EQ(cpu.read(DMA_MM2S + DMA_CURDESC), 0u);
  EXPECT_EQ(cpu.read(DMA_MM2S + DMA_CR), 0u);
}

namespace {

// Simple-mode S2MM from a stream the test fills: a packet of `packet` bytes
// (byte i = i * 7) into a buffer of `length` bytes at `address`.
struct S2mmBench {
  Bench b{config(), "dma"};
  vp::StreamFifo stream{4096};
  std::vector<uint8_t> packet;
  static vp::DmaConfig config() {
    vp::DmaConfig c;
    c.enabled = true;
    c.scatter_gather = false;
    return c;
  }
  S2mmBench(uint32_t address, uint32_t length, size_t bytes) : packet(bytes) {
    for (size_t i = 0; i < bytes; ++i) packet[i] = static_cast<uint8_t>(i * 7);
    stream.producer_paced = false;
    b.engine.take_s2mm_stream_from(stream);
    stream.push(packet.data(), packet.size(), true);
    b.cpu.write(DMA_S2MM + DMA_CR, DMA_CR_RS | DMA_CR_IOC_IRQ_EN | DMA_CR_ERR_IRQ_EN);
    b.cpu.write(DMA_S2MM + DMA_ADDR, address);
    b.cpu.write(DMA_S2MM + DMA_LENGTH, length);
    sc_core::sc_start(sc_core::sc_time(100, sc_core::SC_US));
  }
};

}  // namespace

TEST(AxiDma, S2mmBurstsNeverCrossA4KiBBoundaryAndThePacketLandsWhole) {
  // 600 bytes into a buffer from 0xFD0 (not on a burst boundary): the bursts split at 0x1000 (AXI's
  // 4 KiB rule), each at most the master's burst, the packet whole.
  S2mmBench s(0xFD0, 1000, 600);
  const unsigned burst = s.b.engine.master.burst_bytes();
  uint64_t covered = 0xFD0;
  for (const auto& [address, length] : s.b.memory.write_log) {
    EXPECT_EQ(address, covered);  // in order, no gap
    EXPECT_LE(length, burst);
    EXPECT_EQ(address / 4096, (address + length - 1) / 4096) << "a write at " << address;
    covered = address + length;
  }
  EXPECT_EQ(covered, 0xFD0u + 600u);
  EXPECT_TRUE(std::equal(s.packet.begin(), s.packet.end(), s.b.memory.bytes.begin() + 0xFD0));
  EXPECT_EQ(s.b.cpu.read(DMA_S2MM + DMA_LENGTH), 600u);  // the bytes received
  EXPECT_TRUE(s.b.cpu.read(DMA_S2MM + DMA_SR) & DMA_SR_IOC_IRQ);
}

TEST(AxiDma, AS2mmPacketLongerThanTheBufferFillsItOnlyAndIsDmaIntErr) {
  // PG021: the buffer (100 bytes) ends before the packet (200): its bytes
  // are written, not one past it, and the channel halts with DMAIntErr.
  S2mmBench s(0x2000, 100, 200);
  EXPECT_TRUE(
      std::equal(s.packet.begin(), s.packet.begin() + 100, s.b.memory.bytes.begin() + 0x2000));
  for (size_t i = 100; i < 200; ++i) EXPECT_EQ(s.b.memory.bytes[0x2000 + i], 0) << i;
  const uint32_t sr = s.b.cpu.read(DMA_S2MM + DMA_SR);
  EXPECT_TRUE(sr & DMA_SR_INT_ERR);
  EXPECT_TRUE(sr & DMA_SR_ERR_IRQ);
  EXPECT_TRUE(sr & DMA_SR_HALTED);
}

TEST(AxiDma, Mm2sStreamsAPartialLastBeatInAClockOfItsOwn) {
  // MM2S in simple mode from the test memory into the loopback stream
  // (nobody drains it; its FIFO holds the packets), one transfer at a time,
  // each timed from its LENGTH write to its IOC interrupt. 8 bytes are 2
  // beats of the 4-byte stream, 9 bytes 3, 12 bytes 3: the 9-byte transfer
  // ends one DMA clock after the 8-byte one (same read, same memory answer).
  const vp::DmaConfig config = S2mmBench::config();
  Bench b(config, "dma");
  ASSERT_EQ(config.stream_bytes, 4u);
  std::vector<sc_core::sc_time> took;
  sc_core::sc_event ioc;
  b.engine.irq.connect([&] { ioc.notify(sc_core::SC_ZERO_TIME); });
  sc_core::sc_spawn([&] {
    b.cpu.write(DMA_MM2S + DMA_CR, DMA_CR_RS | DMA_CR_IOC_IRQ_EN);
    for (unsigned length : {8u, 9u, 12u}) {
      b.cpu.write(DMA_MM2S + DMA_SR, DMA_SR_IOC_IRQ);  // acknowledge the last one
      b.cpu.write(DMA_MM2S + DMA_ADDR, 0x100);
      const sc_core::sc_time start = sc_core::sc_time_stamp();
      b.cpu.write(DMA_MM2S + DMA_LENGTH, length);
      sc_core::wait(ioc);
      took.push_back(sc_core::sc_time_stamp() - start);
      sc_core::wait(sc_core::sc_time(1, sc_core::SC_US));
    }
  });
  sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_US));
  ASSERT_EQ(took.size(), 3u);
  const sc_core::sc_time clock = vp::ClockDomain("dma", config.clock).cycles(1);
  EXPECT_EQ(took[1] - took[0], clock);
  EXPECT_EQ(took[2], took[1]);
}
