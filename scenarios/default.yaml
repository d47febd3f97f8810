# The flagship: what the platform is for. Monocular EKF-SLAM with active
# search (seed 001) as firmware on the Cortex-A9 ISS, with the FAST + BRIEF
# extractor and the 20-core BRIEF correlator in the PL, on the ZedBoard's
# memory map, while two other masters load the DDR moderately (another
# camera's 16-bit frames written on HP1, a display's 32-bit frame read on
# HP3). The synthetic VGA camera at 30 fps circles the textured
# room (it turns and translates); the firmware keeps a 20-landmark map,
# arms the correlator with each landmark's 3-sigma window before the next
# frame and updates the filter with at most 6 matches a frame. 60 frames.
# Read: metrics.json frames.fps and frames.latency_ms, ate.json (the
# trajectory against the truth, Sim(3)-aligned), frames.csv, trace.json
# (the firmware's phases: predict, search setup, correlate wait, update,
# init). slam_ekf_hw_corr.yaml is the 300-frame run without the load.
platform:
  ddr:
    base: 0x00000000
    size: 512 MiB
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
  - name: video_writer     # another camera's frames on HP1
    port: hp1
    read_fraction: 0.0
    pattern: sequential
    base: 0x10000000
    size: 600 KiB          # one 640x480 16-bit frame
    burst_bytes: 128
    bandwidth_MBps: 36.9   # 640 * 480 * 2 B * 60 fps
  - name: display_reader   # a display controller scanning out its frame on HP3
    port: hp3
    read_fraction: 1.0
    pattern: sequential
    base: 0x14000000
    size: 1200 KiB         # one 640x480 32-bit frame
    burst_bytes: 128
    bandwidth_MBps: 73.7   # 640 * 480 * 4 B * 60 fps
camera:
  fps: 30
  start: 1 ms  # after the firmware has armed the capture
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
    drop_late_frames: true  # a late arming skips a frame, as a real system would
run:
  frames: 60
  sim_time: 4 s
  seed: 1
  dump_tracks: true
  trace:
    categories: [camera, frames, fw, ip]
