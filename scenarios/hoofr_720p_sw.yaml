# The HOOFR front end (seed 000) at 720p, extraction and matching on the CPU: the synthetic 1280x720
# camera at 30 fps on the CEA-861 720p timing (1650 x 750 clocks at 74.25
# MHz: each frame read out in 1/60 s, the rest of the period vertical
# blanking), turning in the textured room. With twice the line width the
# extractor's 60 line buffers take 76,800 bytes (still 60 BRAM18); the
# keypoints per frame, the matching time and the frame rate against VGA
# (hoofr_vga_sw.yaml).
platform:
  vdma:
    enabled: true
    port: hp0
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
  timing: 720p
  fps: 30
  start: 1 ms  # after the firmware has armed the capture
  source:
    kind: synthetic
    scene: room_box
    trajectory: rotation
    speed_mps: 0.3
software:
  firmware: hoofr
  mapping:
    hoofr_extract: sw
    hoofr_match: sw
run:
  frames: 10
  sim_time: 2 s
  dump_features: true
  dump_matches: true
  trace:
    categories: [camera, frames, fw, ip]
