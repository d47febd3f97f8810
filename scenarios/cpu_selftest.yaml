# The firmware self-test: float and NEON math, the global timer, a timer
# interrupt taken from WFI, nested interrupt priorities, a register read back
# from every peripheral. Exit code 0 when every check passes; the results
# struct is written to symbols/selftest_results.bin for the host to verify.
software:
  firmware: selftest
  dump_symbols: [selftest_results]
run:
  frames: 0
  sim_time: 100 ms
