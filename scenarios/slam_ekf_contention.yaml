# Monocular EKF-SLAM with the correlator under bus contention:
# slam_ekf_hw_corr.yaml with two traffic generators loading the DDR with
# random 128-byte reads and writes (half each), one on HP1 offering
# 1,500 MB/s and one on GP0 500 MB/s. The CPU's cache misses (the filter's
# covariance is 141 KB, larger than the L2's share it gets), the VDMA's
# frame writes and the DMA's corner lists wait behind them at the DDR
# controller: the firmware's phases stretch, the frame's latency grows, and
# once the update, new landmarks and the next prediction no longer fit
# between two frames the correlator is armed late and a frame is skipped
# (drop_late_frames: true). What bus contention takes back: frames.fps,
# frames.latency_ms, the fw slices, ate.json. Sweep the load with
# --set traffic.0.bandwidth_MBps=... (and traffic.1);
# tests/integration/test_slam_ekf.cpp runs three levels.
platform:
  cpu:
    memory_model: cache  # the CPU's L2 misses go to the DDR through its port, and queue too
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
traffic:
  - name: load_hp1
    port: hp1
    pattern: random
    read_fraction: 0.5
    base: 0x10000000
    size: 64 MiB
    burst_bytes: 128
    outstanding: 8
    bandwidth_MBps: 1500
  - name: load_gp0
    port: gp0
    pattern: random
    read_fraction: 0.5
    base: 0x14000000
    size: 64 MiB
    burst_bytes: 128
    outstanding: 8
    bandwidth_MBps: 500
camera:
  fps: 30
  start: 5 ms  # after the firmware has armed the capture (its set-up is slower under the load)
  source:
    kind: synthetic
    scene: room_box
    trajectory: circle
    speed_mps: 0.3
software:
  firmware: slam_ekf
  mapping:
    correlate: hw
  slam:
    known_depth_m: 2.0
    # A smooth, vehicle-like motion (the circle's own centripetal
    # acceleration is 0.09 m/s^2, its angular acceleration none), not
    # MonoSLAM's hand-held 4 m/s^2 and 6 rad/s^2.
    acceleration_sigma: 0.5
    angular_acceleration_sigma: 0.5
    drop_late_frames: true  # under load a late arming skips a frame, as a real system would
run:
  frames: 30  # a second of DDR traffic is some 20 million transactions to simulate
  sim_time: 3 s
  dump_tracks: true
  trace:
    categories: [camera, frames, fw, ip]
