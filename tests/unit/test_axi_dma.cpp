// The AXI DMA's register table (its transfers, both modes, from firmware:
// tests/integration/test_dma.cpp).
#include <gtest/gtest.h>

#include "model_fixtures.h"
#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/periph/axi_dma/axi_dma.h"
#include "vp/periph/axi_dma/regs.h"

TEST(AxiDma, RegistersFollowTheirTable) {
  test::ServiceSet shared;
  vp::AxiDma dma("dma", shared.services, vp::DmaConfig{}, 8);
  test::AtMemory memory("memory");
  dma.master.socket.bind(memory.socket);
  test::RegisterPort cpu(dma);
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  // Both channels halted after reset, with scatter-gather included (the default).
  const uint32_t halted = DMA_SR_HALTED | DMA_SR_SG_INCLD;
  test::expect_register_table_behaviour(dma, cpu,
                                        {{DMA_MM2S + DMA_SR, halted}, {DMA_S2MM + DMA_SR, halted}});
}

TEST(AxiDma, ResetReturnsEveryRegisterToItsTableValue) {
  test::ServiceSet shared;
  vp::AxiDma dma("dma", shared.services, vp::DmaConfig{}, 8);
  test::AtMemory memory("memory");
  dma.master.socket.bind(memory.socket);
  test::RegisterPort cpu(dma);
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  cpu.write(DMA_S2MM + DMA_ADDR, 0x1234);
  cpu.write(DMA_MM2S + DMA_CURDESC, 0x1000);
  cpu.write(DMA_MM2S + DMA_CR, DMA_CR_IOC_IRQ_EN);
  cpu.write(DMA_MM2S + DMA_CR, DMA_CR_RESET);
  EXPECT_EQ(cpu.read(DMA_S2MM + DMA_ADDR), 0u);
  EXPECT_EQ(cpu.read(DMA_MM2S + DMA_CURDESC), 0u);
  EXPECT_EQ(cpu.read(DMA_MM2S + DMA_CR), 0u);
}
