# The AXI DMA from firmware: a 4 KiB memory -> stream -> memory loopback over
# HP2 with scatter-gather descriptors (--set platform.dma.scatter_gather=false
# for simple mode), IOC interrupts, then a bad address and a zero length.
platform:
  dma:
    enabled: true
    port: hp2
software:
  firmware: dma_test
  dump_symbols: [dma_test_results]
run:
  frames: 0
  sim_time: 50 ms
  trace:
    categories: [fw, mem, bus]
