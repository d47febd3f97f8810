# A design-space sweep of the BRIEF correlator under feature tracking
# (track_hw_corr's set-up, 10 frames a point): cores x popcount variant x
# pixel clock, 27 points. `slamvp sweep scenarios/sweep_correlator.yaml`
# runs them (slamvp run runs the scenario as written: 20 cores, lut6, the
# VGA pixel clock). Fewer cores search fewer of the 20 tracks' windows
# (correlator.active_per_frame); the popcount variant sets the pipeline's
# depth and its fmax (bram's 140 MHz bounds the clocks swept); a faster pixel
# clock reads each frame out sooner at the same 30 fps, so the latency falls
# with it.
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
  correlator:
    enabled: true
    n: 20
    popcount: lut6
camera:
  fps: 30
  start: 1 ms
  source:
    kind: synthetic
    scene: room_box
    trajectory: rotation
    speed_mps: 0.3
software:
  firmware: track
  mapping:
    correlate: hw
  track:
    max_tracks: 20
    drop_late_frames: true
run:
  frames: 10
  trace:
    categories: []
sweep:
  grid:
    ips.correlator.n: [5, 10, 20]
    ips.correlator.popcount: [adder_tree, lut6, bram]
    camera.pclk_hz: [25.175 MHz, 75 MHz, 140 MHz]
  metrics:
    - frames.count
    - frames.fps
    - frames.latency_ms.p50
    - frames.latency_ms.p99
    - correlator.active_per_frame.mean
    - correlator.result_time_ms.max
    - cpu.idle_fraction
