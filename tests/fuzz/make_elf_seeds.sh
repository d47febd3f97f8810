#!/bin/sh
# Writes the ELF fuzz target's seed corpus (corpus/elf/): a minimal ARM
# executable with every part the loader reads (a loadable text and data
# segment, .bss, a symbol table, a .slamvp.needs section), the same without
# its section headers' symbols (stripped), and a known loader crash (the
# symbol table's sh_link naming the NOBITS .bss). Small on purpose: libFuzzer
# mutates small inputs faster. Needs arm-none-eabi-gcc (scripts/setup.sh).
set -eu
out="$(cd "$(dirname "$0")" && pwd)/corpus/elf"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/seed.S" <<'ASM'
  .syntax unified
  .arm
  .text
  .global _start
_start:
  ldr r0, =counter
  b _start
  .data
  .global counter
  .type counter, %object
  .size counter, 4
counter:
  .word 1
  .bss
  .global scratch
  .type scratch, %object
  .size scratch, 64
scratch:
  .space 64
  .section .slamvp.needs,"",%progbits
  .asciz "vdma"
  .asciz "correlator correlate=hw"
ASM
arm-none-eabi-gcc -nostdlib -nostartfiles -Wl,-Ttext=0x00100000 -Wl,--build-id=none -Wl,-N \
  -o "$work/minimal.elf" "$work/seed.S"
cp "$work/minimal.elf" "$out/minimal.elf"
arm-none-eabi-strip -o "$out/stripped.elf" "$work/minimal.elf"
python3 - "$work/minimal.elf" "$out/symtab_links_nobits.elf" <<'PY'
import struct, sys
data = bytearray(open(sys.argv[1], "rb").read())
shoff, = struct.unpack_from("<I", data, 0x20)
shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x2E)
types = [struct.unpack_from("<I", data, shoff + i * shentsize + 4)[0] for i in range(shnum)]
symtab, nobits = types.index(2), types.index(8)  # SHT_SYMTAB, SHT_NOBITS
struct.pack_into("<I", data, shoff + symtab * shentsize + 24, nobits)  # its sh_link
open(sys.argv[2], "wb").write(data)
PY
ls -l "$out"
