# FAST + BRIEF features of each frame by the IP: the synthetic VGA camera at
# 30 fps streams into the IP (and into the VDMA, which keeps every frame in
# DDR); the IP's records go through the AXI DMA's S2MM channel into a list
# buffer per frame; the firmware (`features`) re-arms the DMA at each list,
# reports it and prints its count. frames.csv: t_features_ns, the last
# feature of the frame in DDR, and features. features_sw.yaml is the same
# with the extraction on the CPU; both dump identical features/.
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
    max_features: 1000
camera:
  fps: 30
  start: 1 ms  # after the firmware has armed the capture
  source:
    kind: synthetic
    scene: room_box
    trajectory: circle
software:
  firmware: features
  mapping:
    extract: hw
run:
  frames: 10
  sim_time: 1 s
  dump_features: true
  trace:
    categories: [camera, frames, fw, ip, mem]
