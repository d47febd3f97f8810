# Firmware that reads an unmapped address: the run fails with one line naming
# the fault, the PC, the address and the instruction word.
software:
  firmware: fault_unmapped
run:
  frames: 0
  sim_time: 100 ms
