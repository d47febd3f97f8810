# Feature tracking at 720p: the synthetic 1280x720 camera at 30 fps on the
# CEA-861 720p timing (1650 x 750 clocks at 74.25 MHz, so each frame is read
# out in 1/60 s and the rest of the 1/30 s period is extra vertical
# blanking), turning in the textured room; the FAST + BRIEF IP seeds up to
# 20 tracks, the correlator searches their windows on the pixel stream, the
# firmware (`track`, which reads the camera's size from the platform)
# updates and refills the tracks. 30 frames: does the HW pipeline keep the
# frame rate at 720p (frames.fps, frames.period_ms), and how far behind the
# readout is each pose (latency_ns)?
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
  timing: 720p
  fps: 30
  start: 1 ms  # after the firmware has armed the capture
  source:
    kind: synthetic
    scene: room_box
    trajectory: rotation
    speed_mps: 0.3
software:
  firmware: track
  mapping:
    correlate: hw
  track:
    max_tracks: 20
    drop_late_frames: true
run:
  frames: 30
  sim_time: 3 s
  dump_tracks: true
  trace:
    categories: [camera, frames, fw, ip]
