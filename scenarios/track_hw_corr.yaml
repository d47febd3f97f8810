# Feature tracking with the correlator IP: the synthetic VGA camera at 30 fps
# turning in the textured room; the FAST + BRIEF IP seeds up to 20 tracks,
# the correlator searches each track's predicted window on the pixel stream
# (armed between frames), the firmware (`track`) updates and refills the
# tracks. 60 frames. frames.csv: t_pose_ns (end of each frame's processing),
# processed, matches; tracks.csv. track_sw_corr.yaml searches on the CPU.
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
    correlate: hw
  track:
    max_tracks: 20
    drop_late_frames: true
run:
  frames: 60
  sim_time: 5 s
  dump_tracks: true
  trace:
    categories: [camera, frames, fw, ip]
