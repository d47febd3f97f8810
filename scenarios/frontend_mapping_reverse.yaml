# frontend_mapping.yaml the other way round: keypoints extracted by the
# CPU, matching on the HOOFR matcher IP (over HP3), the pose on the CPU.
# The CPU's extraction sets the frame rate; every frame is taken in order
# (the trajectory is frontend_rgbd_hw's); the matcher takes the CPU's lists
# from DDR.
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
    hoofr_match: hw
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
  trace:
    categories: [camera, frames, fw, ip]
