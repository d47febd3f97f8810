# The RGB-D HOOFR front end (seed 000) at VGA 30 fps with both IPs: the
# synthetic camera circles the textured room (1 m radius, looking outwards:
# it turns and translates), its grey stream into the HOOFR extractor and the
# VDMA, its depth stream (16-bit, 5000 per metre) through the second VDMA
# on HP1; the HOOFR matcher matches each frame against the keyframe on HP3;
# the CPU (`frontend`) estimates the pose. Does the trajectory stay on the
# truth (ate.json, metrics slam) and what are frame rate and latency
# (frames.fps, frames.latency_ms, frames.csv t_extract_ns / t_match_ns /
# t_pose_ns)? frontend_rgbd_sw.yaml is the same on the CPU.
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
    hoofr_match: hw
run:
  frames: 60
  sim_time: 4 s
  dump_depth: true  # depth/: the depth images the front end was given
  trace:
    categories: [camera, frames, fw, ip]
