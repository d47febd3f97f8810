# Monocular EKF-SLAM with active search (seed 001) at VGA 30 fps, the
# correlator searching: the synthetic camera circles the textured room
# (1 m radius, looking outwards: it turns and translates, 0.3 m/s, 3 m in
# the 300 frames). The FAST + BRIEF IP gives each frame's corners; the
# firmware (`slam_ekf`, sw/slam/mono_slam.h) predicts each landmark of its
# 20-landmark map, arms the correlator with the landmarks' 3-sigma windows
# before the next frame, updates the filter with at most 6 of the matches
# and starts new landmarks at FAST corners. The first landmarks are put at
# the 2 m the camera starts from the wall it faces (MonoSLAM's known
# target: the map's scale); the motion model expects a smooth motion.
# Every frame in order (drop_late_frames: false),
# so slam_ekf_sw_corr.yaml, the same on the CPU, gives the same trajectory.
# What to read: ate.json (Sim(3)-aligned), frames.fps, frames.latency_ms,
# the fw slices of trace.json (predict, search setup, correlate wait,
# update, init).
platform:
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
    drop_late_frames: false
    frame_buffers: 32  # the CPU's search of the first frames' wide windows lags
run:
  frames: 300
  sim_time: 12 s
  dump_tracks: true
  trace:
    categories: [camera, frames, fw, ip]
