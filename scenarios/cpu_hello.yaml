# The smallest firmware on the Cortex-A9: prints one line on the UART and
# exits with code 0, which ends the run.
software:
  firmware: hello
run:
  frames: 0
  sim_time: 100 ms
