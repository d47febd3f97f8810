# The HOOFR front end (seed 000) at VGA on the CPU: hoofr_vga_hw.yaml with
# extraction and matching in the firmware (sw/vision/hoofr_*_sw.c) over the
# frames the VDMA wrote. The IPs stay in the platform: the extractor's
# registers hold the settings both paths take. Same camera, same keypoints
# and matches (hoofr/ and matches.csv byte-identical to the IPs'); what it
# costs the ARM (stages.extract_ms, stages.match_ms, hoofr.cpu_cycles_per_match)
# and the frame rate that leaves (frames.fps; the firmware takes the newest
# frame when behind and reports the others as skipped).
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
    hoofr_extract: sw
    hoofr_match: sw
run:
  frames: 10
  sim_time: 4 s
  dump_features: true
  dump_matches: true
  trace:
    categories: [camera, frames, fw, ip]
