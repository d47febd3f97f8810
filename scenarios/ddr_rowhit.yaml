# One master on HP0 reading 32-byte bursts one at a time (sequential addresses):
# with one transaction in flight, bandwidth is bytes / latency, so the ratio
# of ddr_rowhit to ddr_random bandwidth is the ratio of row-miss to row-hit
# latency through the same path.
traffic:
  - name: tg0
    port: hp0
    pattern: sequential
    base: 0x01000000
    size: 64 MiB
    burst_bytes: 32
    outstanding: 1
run:
  frames: 0
  sim_time: 500 us
  trace:
    categories: [mem]
