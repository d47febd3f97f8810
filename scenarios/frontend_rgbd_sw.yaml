# frontend_rgbd_hw.yaml with extraction and matching on the CPU (the IPs'
# software twins, byte-identical results): the same camera, the same depth
# stream, the same pose code. The CPU takes longer than a frame period to
# extract a VGA frame; it takes every frame in order (software.frontend
# drop_late_frames: false), so its trajectory.tum is frontend_rgbd_hw's,
# while its latency grows frame by frame. How much frame rate and latency
# does the FPGA buy (frames.fps, frames.latency_ms, stages.*_ms)?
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
    hoofr_extract: sw
    hoofr_match: sw
  frontend:
    # Every frame in order, so the trajectory is frontend_rgbd_hw's frame
    # for frame; the CPU falls behind (latency grows by the time it is
    # slower than the camera each frame) and 32 buffers hold the lag of
    # this run's frames.
    drop_late_frames: false
    frame_buffers: 32
run:
  frames: 60
  sim_time: 4 s
  dump_depth: true  # depth/: the depth images the front end was given
  trace:
    categories: [camera, frames, fw, ip]
