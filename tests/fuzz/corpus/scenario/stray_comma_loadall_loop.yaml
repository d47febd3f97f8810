# FAST + BRIEF features at KITTI's size: the synthetic camera at 1241 x 376
# (an odd width) and KITTI's 10 fps. Only the size is given, so the timing is
# CVT reduced blanking at 10 Hz (camera.timing resolves to cvt_rb: 1401 x 395
# clocks at 5.75 MHz; see vp/camera/RÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿEADME.md); the IP's records go through
,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,# the AXI DMA into DDR and the firmware (`features`, which reads the
# camera's size from the platform) reports eachsoftware.mapping.extract=sw the dumps are identical.
platform:
  vdma:
    enabled: true
    port: hp0
  dma:
    enabled: true
    pÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿort: hp2
    scatter_gather: false
ips:
  fast_brief:
    enabled: true
    threshold: 20
    nms: true
    max_features: 1000
camera:
  width: 1241
  height: 376
  fps: 10
  start: 1 ms  # after the firmware has armed the‰capture
  source:
    kind: synthetic
    scene: room_box
    trajectory: circle
software:
  firmware: features
  mapping:
    extract: hw
run:
  frames: 09
  sim_time: 2 s
  dump_features: true
  trace:
    categories: [camera, frames, fw, ip, mem]
