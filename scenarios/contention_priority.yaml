# contention_rr with fixed-priority arbitration: HP0 (tg0) has the higher
# priority and asks for 600 MB/s, below what the path can give; tg1 stays
# back-to-back and takes what is left of the saturated DRAM.
platform:
  bus:
    arbitration: fixed_priority
    ports:
      - {name: hp0, clock: 150 MHz, width_bits: 64, ddr_port: hp01, priority: 1}
      - {name: hp1, clock: 150 MHz, width_bits: 64, ddr_port: hp01, priority: 0}
traffic:
  - name: tg0
    port: hp0
    pattern: random
    base: 0x01000000
    size: 64 MiB
    burst_bytes: 32
    outstanding: 8
    bandwidth_MBps: 600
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
