# Tracking under DDR contention: track_hw_corr's pipeline (the VDMA on HP0,
# the feature DMA on HP2, 10 frames a point) while a generator on HP3 loads
# the DDR with random 128-byte reads and writes at 200 to 1,600 MB/s and
# unthrottled (0: back to back, about 2.1 GB/s here), under the DDR
# controller's round-robin and fixed-priority port arbitration (hp01, the
# VDMA's port, first). `slamvp sweep scenarios/sweep_contention.yaml`: 5 x 2
# points; the VDMA's bus latency and wait grow with the load, its readout
# latency does not (the line buffer absorbs the waits), and fixed priority
# takes back a few per cent of the wait. slamvp run runs it as written
# (400 MB/s, round robin).
platform:
  ddr:
    port_arbitration: round_robin
    ports:  # the default controller ports, hp01 (the VDMA's) with the higher priority
      - {name: cpu}
      - {name: hp01, priority: 1}
      - {name: hp23}
      - {name: other}
  vdma:
    enabled: true
    port: hp0
  dma:
    enabled: true
    port: hp2
    scatter_gather: false
ips:
  fast_brief:
    enabled: true
    threshold: 20
    nms: true
    max_features: 1000
  correlator:
    enabled: true
    n: 20
    popcount: lut6
camera:
  fps: 30
  start: 1 ms
  source:
    kind: synthetic
    scene: room_box
    trajectory: rotation
    speed_mps: 0.3
traffic:
  - name: load
    port: hp3
    pattern: random
    read_fraction: 0.5
    base: 0x10000000
    size: 64 MiB
    burst_bytes: 128
    outstanding: 8
    bandwidth_MBps: 400
software:
  firmware: track
  mapping:
    correlate: hw
  track:
    max_tracks: 20
    drop_late_frames: true
run:
  frames: 10
  trace:
    categories: []
sweep:
  grid:
    traffic.0.bandwidth_MBps: [200, 400, 800, 1600, 0]
    platform.ddr.port_arbitration: [round_robin, fixed_priority]
  metrics:
    - frames.count
    - frames.fps
    - frames.latency_ms.p50
    - frames.latency_ms.p99
    - bus.masters.vdma.latency_ns.p99
    - bus.masters.vdma.wait_ns
    - bus.masters.load.bandwidth_MBps
    - ddr.utilization
