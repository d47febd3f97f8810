# Matching under bus contention: hoofr_720p_hw.yaml with two traffic
# generators loading the DDR with random 128-byte reads and writes (half
# each), one on HP1 (the VDMA's DDR port, hp01) offering 2,000 MB/s and one
# on GP0 (the "other" port) 600 MB/s: the DDR runs at about 2.7 GB/s, 63 %
# busy. The matcher's reads and writes (HP3, DDR port hp23) wait behind
# theirs at the DDR controller: hoofr_match.match_time_ms and read_time_ms
# grow with the offered load (idle 0.117 ms per frame, here about 0.21 ms)
# while compare_time_ms does not. Sweep it with --set
# traffic.0.bandwidth_MBps=... (and traffic.1); tests/integration/test_hoofr.cpp
# runs five loads.
platform:
  vdma:
    enabled: true
    port: hp0
  dma:
    enabled: true
    port: hp2
    scatter_gather: false
ips:
  hoofr_extract:
    enabled: true
  hoofr_match:
    enabled: true
    port: hp3
traffic:
  - name: load_hp1
    port: hp1
    pattern: random
    read_fraction: 0.5
    base: 0x10000000
    size: 64 MiB
    burst_bytes: 128
    outstanding: 8
    bandwidth_MBps: 2000
  - name: load_gp0
    port: gp0
    pattern: random
    read_fraction: 0.5
    base: 0x14000000
    size: 64 MiB
    burst_bytes: 128
    outstanding: 8
    bandwidth_MBps: 600
camera:
  timing: 720p
  fps: 30
  start: 1 ms  # after the firmware has armed the capture
  source:
    kind: synthetic
    scene: room_box
    trajectory: rotation
    speed_mps: 0.3
software:
  firmware: hoofr
  mapping:
    hoofr_extract: hw
    hoofr_match: hw
run:
  frames: 10
  sim_time: 4 s
  trace:
    categories: [frames, fw, ip, mem]
