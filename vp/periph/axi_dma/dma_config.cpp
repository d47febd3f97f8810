#include "dma_config.h"

#include "vp/periph/axi_dma/regs.h"
#include "vp/scenario/components.h"

namespace vp::config {

void bind(Binder& b, DmaConfig& c) {
  b.value(field("enabled", c.enabled, "put the AXI DMA in the platform"));
  b.value(field("port", c.port, "the bus port (platform.bus.ports.N.name) its AXI master drives"));
  b.value(
      field("clock", c.clock, "the DMA's clock: stream beats and the delay timer").range(1e6, 1e9));
  b.value(field("stream_bytes", c.stream_bytes, "AXI4-Stream data width, bytes per clock")
              .range(1, 128));
  b.value(
      field("max_burst_beats", c.max_burst_beats, "longest burst, in data beats").range(1, 256));
  b.value(field("outstanding", c.outstanding, "transactions in flight at most").range(1, 64));
  b.value(
      field("loopback_fifo", c.loopback_fifo, "the FIFO from the MM2S stream to the S2MM stream")
          .range(64, 1 << 24));
  b.value(field("scatter_gather", c.scatter_gather,
                "descriptor chains (C_INCLUDE_SG); false: simple mode (address and length)"));
}

}  // namespace vp::config

namespace {
constexpr vp::RegisterInfo kRegisters[] = {DMA_REGISTERS(SLAMVP_REGISTER)};
}  // namespace

const vp::ComponentSection& vp::dma_section() {
  static const ComponentSection section{"dma",
                                        "platform",
                                        "the AXI DMA: memory to stream and stream to memory",
                                        default_config<DmaConfig>,
                                        bus_port_of<DmaConfig>,
                                        nullptr,
                                        false,
                                        nullptr,
                                        {},
                                        nullptr,
                                        register_table(kRegisters, "vp/periph/axi_dma/README.md")};
  return section;
}
