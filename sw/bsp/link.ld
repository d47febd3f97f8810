/* Firmware memory layout: one region of DDR (vp/periph/memory_map.h). */
ENTRY(_start)

MEMORY
{
  RAM (rwx) : ORIGIN = 0x00100000, LENGTH = 0x01F00000
}

STACK_SIZE_SVC = 0x10000;
STACK_SIZE_IRQ = 0x4000;
STACK_SIZE_ABT = 0x1000;
STACK_SIZE_UND = 0x1000;

SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
  } > RAM
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > RAM
  /* C++ static constructors, run by startup.S before main. */
  .init_array : ALIGN(4) {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > RAM
  .data : ALIGN(8) {
    __data_start = .;
    *(.data .data.*)
    __data_end = .;
  } > RAM
  .bss (NOLOAD) : ALIGN(8) {
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    __bss_end = .;
  } > RAM
  .heap (NOLOAD) : ALIGN(8) {
    __heap_start = .;
    . = ORIGIN(RAM) + LENGTH(RAM) - STACK_SIZE_SVC - STACK_SIZE_IRQ - STACK_SIZE_ABT - STACK_SIZE_UND;
    __heap_end = .;
  } > RAM
  .stacks (NOLOAD) : ALIGN(8) {
    . += STACK_SIZE_UND; __stack_und = .;
    . += STACK_SIZE_ABT; __stack_abt = .;
    . += STACK_SIZE_IRQ; __stack_irq = .;
    . += STACK_SIZE_SVC; __stack_svc = .;
  } > RAM
  /* What the firmware needs of the platform (needs.h): read by the platform, not loaded. */
  .slamvp.needs 0 (INFO) : { KEEP(*(.slamvp.needs)) }
}
