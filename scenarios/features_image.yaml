# FAST + BRIEF features of real images: the sample images of
# ../shared/data/images (OpenCV's sample data), resized to the camera's VGA,
# one per frame, through the IP (--set software.mapping.extract=sw for the
# CPU). The run ends when the folder has run out. Needs ../shared/data.
# 5 fps: these images have up to 4,000 corners at t = 20, and the CPU takes
# up to ~95 ms for one (the IP is done within the frame at any rate).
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
    max_features: 2000
camera:
  fps: 5
  start: 1 ms  # after the firmware has armed the capture
  source:
    kind: folder
    path: ../../shared/data/images
    size_policy: resize
software:
  firmware: features
  mapping:
    extract: hw
run:
  frames: 0
  sim_time: 2 s
  dump_features: true
  trace:
    categories: [camera, frames, fw, ip]
