# Two identical masters, each saturating its HP port (back-to-back) with
# random 32-byte reads. HP0 and HP1 feed the same DDR port (hp01). Every
# read needs an activate: the DRAM's limit is its activate rate (tRRD, tFAW:
# 2,528 MB/s for DDR3-1066), and with its banks working in parallel it comes
# within 7 % of it, about where two HP ports (1,200 MB/s each) end too: each
# master gets about 1,170 MB/s, split evenly by the switch's round robin.
# With --set platform.ddr.scheduler=fr_fcfs_in_order (one request at a time)
# the DRAM is the bottleneck at about 1,556 MB/s.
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
