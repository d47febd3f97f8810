# The platform without firmware, on the ZedBoard's memory map (the default
# scenario until the SLAM loop took its place): a VGA camera at its natural
# 59.94 fps; two bus masters load the DDR3 through the AXI interconnect: a
# frame writer on HP0 at the bandwidth of a 16-bit VGA stream, and a
# CPU-like random reader of 32-byte cache lines on the CPU port. Every trace
# category. Runs in well under a second; the run-output contract tests use
# it.
platform:
  ddr:
    base: 0x00000000
    size: 512 MiB
camera:                    # timing auto: VESA 640x480@60 (800 x 525 at 25.175 MHz)
  width: 640
  height: 480
traffic:
  - name: video_writer
    port: hp0
    read_fraction: 0.0
    pattern: sequential
    base: 0x01000000
    size: 600 KiB          # one 640x480 16-bit frame
    burst_bytes: 128
    bandwidth_MBps: 36.9   # 640 * 480 * 2 B * 60 fps
  - name: cpu_reader
    port: cpu
    read_fraction: 1.0
    pattern: random
    base: 0x00100000
    size: 4 MiB
    burst_bytes: 32        # a Cortex-A9 L2 line
    bandwidth_MBps: 50
run:
  frames: 3
  seed: 1
  trace:
    categories: [all]
    counter_window: 100 us
