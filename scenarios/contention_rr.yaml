# Two identical masters, each saturating its HP port (back-to-back) with
# random 32-byte reads. HP0 and HP1 feed the same DDR port (hp01), and
# random single-burst reads make the DRAM the bottleneck (its activate rate,
# tRRD and tFAW), so the switch's round-robin arbiter decides the split.
platform:
  bus:
    arbitration: round_robin
traffic:
  - name: tg0
    port: hp0
    pattern: random
    base: 0x01000000
    size: 64 MiB
    burst_bytes: 32
    outstanding: 8
  - name: tg1
    port: hp1
    pattern: random
    base: 0x05000000
    size: 64 MiB
    burst_bytes: 32
    outstanding: 8
run:
  frames: 0
  sim_time: 500 us
  trace:
    categories: [mem]
