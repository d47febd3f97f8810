# The RGB-D HOOFR front end with both IPs at 1280x720 30 fps (the CEA-861
# 720p timing, 74.25 MHz pixel clock): the synthetic camera circles the
# textured room, 2.25 times the pixels of VGA through both VDMAs and the
# extractor. Does the pipeline keep 30 fps, and what does the larger image
# do to the pose's cost (stages.pose_ms) and accuracy (ate.json)?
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
  timing: 720p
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
    hoofr_match: hw
run:
  frames: 60
  sim_time: 4 s
  dump_depth: true  # depth/: the depth images the front end was given
  trace:
    categories: [camera, frames, fw, ip]
