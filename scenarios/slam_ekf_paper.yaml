# Seed 001's own set-up, as far as the paper states it: monocular EKF-SLAM
# with active search on a ZedBoard (Zynq-7020, 512 MiB DDR3, the Cortex-A9
# at 667 MHz), FAST + BRIEF in the PL, images read from memory rather than
# from a live sensor, the PL logic at the 80 MHz the paper's bus bridge
# (Xillybus) imposed, a 20-landmark map and at most 6 updates a frame.
# The frames are in DDR before the run (camera.delivery: memory, the frame
# store); the firmware sends each one through the VDMA's read channel to
# the IPs once the previous one is processed, so the rate is the system's,
# not a camera's. Correlation on the CPU as written; the correlator IP with
#   slamvp run scenarios/slam_ekf_paper.yaml --set software.mapping.correlate=hw
# Only the set-up is here: the rates are what the model predicts.
# What to read: metrics.json frames.fps / frames.period_ms / latency, the
# fw slices of trace.json, ate.json.
platform:
  ddr:
    size: 512 MiB
  vdma:
    enabled: true
    port: hp0
  dma:
    enabled: true
    port: hp2
    scatter_gather: false
    clock: 80 MHz  # the PL clock too: the corner lists' stream into DDR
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
  timing: custom
  width: 640
  height: 480
  h_total: 800
  v_total: 525
  pclk_hz: 80 MHz  # the PL clock: the stream out of memory runs at it
  fps: 30          # the sequence's recording rate (its timestamps, the filter's frame period)
  delivery: memory
  source:
    kind: synthetic
    scene: room_box
    trajectory: circle
    speed_mps: 0.3
software:
  firmware: slam_ekf
  mapping:
    correlate: sw
  slam:
    max_landmarks: 20
    max_updates: 6
    known_depth_m: 2.0
    acceleration_sigma: 0.5
    angular_acceleration_sigma: 0.5
    drop_late_frames: false
run:
  frames: 300
  sim_time: 30 s
  dump_tracks: true
  trace:
    categories: [camera, frames, fw, ip, mem]
