x-port: &port hp1
traffic:
  - &writer {name: w, port: *port, base: 0x100000, size: 1 KiB, burst_bytes: 128}
  - <<: *writer
    name: w2
    port: hp2
