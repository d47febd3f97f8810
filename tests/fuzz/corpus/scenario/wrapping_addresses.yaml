platform:
  ddr: {base: 0xFFFFFFFFFFFFF000, size: 4 KiB, preload: [{file: none.bin, address: 0xFFFFFFFFFFFFFFF8}]}
traffic:
  - {port: hp0, base: 0xFFFFFFFFFFFFF000, size: 18446744073709551615 B}
