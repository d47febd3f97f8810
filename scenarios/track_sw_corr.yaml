# Feature tracking with the correlation on the CPU: track_hw_corr.yaml with
# software.mapping.correlate: sw. The firmware searches each window over the
# frame the VDMA wrote; when it falls behind the camera it takes the newest
# frame and reports the skipped ones (processed 0 in frames.csv).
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
    trajectory: rotation
    speed_mps: 0.3
software:
  firmware: track
  mapping:
    correlate: sw
  track:
    max_tracks: 20
    drop_late_frames: true
run:
  frames: 60
  sim_time: 5 s
  dump_tracks: true
  trace:
    categories: [camera, frames, fw, ip]
