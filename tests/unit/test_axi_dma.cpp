// The AXI DMA's register table (its transfers, both modes, from firmware:
// tests/integration/test_dma.cpp).
#include <gtest/gtest.h>

#include "model_fixtures.h"
#include "tests/support/device_bench.h"
#include "tests/support/services.h"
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
