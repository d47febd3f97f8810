# FAST + BRIEF features of each frame by the CPU: features_hw.yaml with
# software.mapping.extract: sw. The VDMA writes each frame into DDR and the
# firmware runs the same extraction (sw/vision/fast_brief_sw.c) on it; the
# IP stays idle. Its features/ are byte-identical to features_hw's.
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
camera:
  fps: 30
  start: 1 ms  # after the firmware has armed the capture
  source:
    kind: synthetic
    scene: room_box
    trajectory: circle
software:
  firmware: features
  mapping:
    extract: sw
run:
  frames: 10
  sim_time: 1 s
  dump_features: true
  trace:
    categories: [camera, frames, fw, ip, mem]
