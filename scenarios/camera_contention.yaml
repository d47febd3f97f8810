# camera_vga under a saturated DDR: two generators with eight random 128-byte
# reads and writes in flight each, on HP1 (sharing the VDMA's DDR port hp01)
# and HP2. The VDMA's writes queue behind theirs: bus.masters.vdma.latency_ns
# and wait_ns grow, and each frame reaches DDR later after its readout
# (frames.csv: t_vdma_ns - t_end_ns). A line that finds the line buffer full
# is dropped (vdma.dropped_lines, VDMASR.VDMAIntErr, a "line dropped" instant
# on the vdma track): a VGA stream needs 25 MB/s, and the 4 KiB line buffer
# absorbs these waits, so none is. Compare with camera_vga.
platform:
  vdma:
    enabled: true
    port: hp0
traffic:
  - name: load_hp1
    port: hp1
    pattern: random
    read_fraction: 0.5
    base: 0x10000000
    size: 64 MiB
    burst_bytes: 128
    outstanding: 8
  - name: load_hp2
    port: hp2
    pattern: random
    read_fraction: 0.5
    base: 0x14000000
    size: 64 MiB
    burst_bytes: 128
    outstanding: 8
software:
  firmware: camera_frames
  dump_symbols: [camera_frames_results]
run:
  frames: 0
  sim_time: 200 ms
  trace:
    categories: [camera, frames, fw, mem]
