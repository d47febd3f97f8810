# The RGB-D HOOFR front end at VGA 30 fps split between FPGA and CPU: the
# HOOFR extractor IP on the stream, matching against the keyframe on the
# CPU (the matcher's software twin), the pose on the CPU.
# frontend_mapping_reverse.yaml is the other split. Which block is worth
# its FPGA area (frames.fps, frames.latency_ms, stages.*_ms)?
platform:
  vdma:
    enabled: true
    port: hp0
  depth_vdma:
    enabled: true
    port: hp1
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
camera:
  fps: 30
  start: 1 ms  # after the firmware has armed the capture
  source:
    kind: synthetic
    scene: room_box
    trajectory: circle
    speed_mps: 0.5
software:
  firmware: frontend
  mapping:
    hoofr_extract: hw
    hoofr_match: sw
run:
  frames: 60
  sim_time: 4 s
  trace:
    categories: [camera, frames, fw, ip]
