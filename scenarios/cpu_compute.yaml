# A compute-bound firmware loop: the ISS's speed in the platform (host_mips).
software:
  firmware: compute
run:
  frames: 0
  sim_time: 1 s
  trace:
    categories: []
