platform:
  ddr: {base: 0x00000000, size: 64 MiB, model: ddr3}
camera: {width: 64, height: 48, fps: 30}
traffic:
  - {name: a, port: hp0, read_fraction: 0.5, pattern: strided, stride: 256 B, base: 0x1000, size: 4 KiB, burst_bytes: 64, bandwidth_MBps: 10}
  - name: b
    port: cpu
    pattern: random
    base: 0x2000
    size: 8 KiB
    on: 10 us
    off: 5 us
run: {frames: 1, sim_time: 2 ms, seed: 7, trace: {categories: [bus, mem], counter_window: 1 us}}
