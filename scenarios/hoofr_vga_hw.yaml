# The HOOFR front end (seed 000) at VGA with both IPs: the synthetic 640x480
# camera at 30 fps, turning in the textured room, streams into the HOOFR
# extractor (and into the VDMA, which keeps every frame in DDR); each
# frame's keypoints come through the AXI DMA's S2MM channel; the HOOFR
# matcher matches them against the previous frame's over its AXI master on
# HP3; the firmware (`hoofr`) applies the threshold and the ratio test and
# reports the matches. What does matching cost on the FPGA
# (stages.match_ms, hoofr_match.cycles_per_match) and does the pipeline keep
# 30 fps (frames.fps)? hoofr_vga_sw.yaml is the same on the CPU; both dump
# identical hoofr/ and matches.csv.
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
    hoofr_extract: hw
    hoofr_match: hw
run:
  frames: 10
  sim_time: 2 s
  dump_features: true
  dump_matches: true
  trace:
    categories: [camera, frames, fw, ip]
