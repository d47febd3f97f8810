# A compute-bound firmware loop: the ISS's speed in the platform (host_mips).
# No camera: the CPU alone (slamvp_bench_iss runs this scenario with
# --set software.compute.rounds=120000000, about 10^9 instructions).
camera:
  enabled: false
software:
  firmware: compute
  compute:
    rounds: 5000000  # about 45 M instructions
run:
  frames: 0
  sim_time: 1 s
  trace:
    categories: []
