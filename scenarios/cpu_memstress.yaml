# The cache model under contention: the memstress firmware copies 512 KiB
# into another 512 KiB buffer (together twice the L2) and reads one byte per
# cache line, with memory_model: cache, so every miss is a line fill (and
# every dirty eviction a write-back) on the CPU's DDR port, while a generator
# with eight random 128-byte reads and writes in flight saturates the DDR
# through HP0. Run it with --set traffic=[] to see the same
# firmware on a quiet DDR.
platform:
  cpu:
    memory_model: cache
traffic:
  - name: dma_hp0
    port: hp0
    pattern: random
    read_fraction: 0.5
    base: 0x10000000
    size: 64 MiB
    burst_bytes: 128
    outstanding: 8
software:
  firmware: memstress
  dump_symbols: [memstress_results]
run:
  frames: 0
  sim_time: 1 s
  trace:
    categories: [fw]
