# Periodic global-timer interrupts (every 100 us) taken from WFI: the firmware
# measures its interrupt latency and period in timer ticks.
software:
  firmware: timer_irq
run:
  frames: 0
  sim_time: 100 ms
