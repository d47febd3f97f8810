/* The platform's physical memory map: one table, shared by the models and
 * the firmware (plain C). The platform's router windows, the CPU's MMIO
 * windows and the firmware's constants all come from it. DDR and the
 * Zynq-7020 peripherals sit where the Zynq puts them; the PL's IPs where
 * Vivado puts them by default behind M_AXI_GP0; the simulation-only devices
 * (sim control, trace marker) in a range the Zynq leaves free. */
#ifndef SLAMVP_MEMORY_MAP_H
#define SLAMVP_MEMORY_MAP_H

#include <stdint.h>

#define SLAMVP_DDR_BASE 0x00000000u
#define SLAMVP_FIRMWARE_BASE 0x00100000u /* firmware image, vectors first */
#define SLAMVP_FIRMWARE_SIZE 0x01F00000u /* 31 MiB: code, data, heap, stacks */

#define SLAMVP_NO_IRQ (-1)

/* The bus windows: the address ranges the CPU sends to its buses as MMIO
 * (outside them and the DDR, an access is to unmapped memory). Inside a
 * window, an address no device decodes is a decode error.
 * Columns: ID, name, base, size, meaning. */
#define SLAMVP_BUS_WINDOWS(W)                                                       \
  W(PL, "pl", 0x40000000u, 0x40000000u, "programmable logic, behind M_AXI_GP0/GP1") \
  W(PS, "ps", 0xE0000000u, 0x20000000u, "the PS's I/O peripherals and the MPCore's private ones")

/* The devices, each in a window. Columns: ID, name (the device's instance,
 * its figures and trace tracks), base, size, its interrupt outputs' GIC-lite
 * inputs (the PL's on the Zynq's IRQ_F2P lines, numbered from 0; the MPCore's
 * global timer is its PPI 27), meaning. */
#define SLAMVP_DEVICES(D)                                                                         \
  D(UART1, "uart", 0xE0001000u, 0x1000u, SLAMVP_NO_IRQ, SLAMVP_NO_IRQ,                            \
    "Zynq UART1 (the ZedBoard's USB-UART): console")                                              \
  D(SIMCTRL, "simctrl", 0xE00F0000u, 0x1000u, SLAMVP_NO_IRQ, SLAMVP_NO_IRQ,                       \
    "simulation control: exit code, software settings, reports")                                  \
  D(TRACEMARK, "tracemark", 0xE00F1000u, 0x1000u, SLAMVP_NO_IRQ, SLAMVP_NO_IRQ,                   \
    "trace marker: firmware phases in trace.json")                                                \
  D(GTIMER, "global_timer", 0xF8F00200u, 0x100u, 27, SLAMVP_NO_IRQ,                               \
    "Cortex-A9 MPCore global timer")                                                              \
  D(GIC, "gic", 0xF8F01000u, 0x1000u, SLAMVP_NO_IRQ, SLAMVP_NO_IRQ,                               \
    "GIC-lite, where the Zynq's GIC distributor sits")                                            \
  D(AXI_DMA, "dma", 0x40400000u, 0x10000u, 5, 6, "AXI DMA: interrupts MM2S, S2MM")                \
  D(VDMA, "vdma", 0x43000000u, 0x10000u, 4, 12, "AXI VDMA: interrupts S2MM (write), MM2S (read)") \
  D(DEPTH_VDMA, "depth_vdma", 0x43010000u, 0x10000u, 11, SLAMVP_NO_IRQ,                           \
    "AXI VDMA for the depth stream (S2MM)")                                                       \
  D(FAST_BRIEF, "fast_brief", 0x43C00000u, 0x10000u, 7, SLAMVP_NO_IRQ,                            \
    "FAST + BRIEF extractor (a custom AXI4-Lite IP)")                                             \
  D(CORRELATOR, "correlator", 0x43C10000u, 0x10000u, 8, SLAMVP_NO_IRQ, "BRIEF correlator")        \
  D(HOOFR_EXTRACT, "hoofr_extract", 0x43C20000u, 0x10000u, 9, SLAMVP_NO_IRQ, "HOOFR extractor")   \
  D(HOOFR_MATCH, "hoofr_match", 0x43C30000u, 0x10000u, 10, SLAMVP_NO_IRQ, "HOOFR matcher")        \
  D(LINE_STATS, "line_stats", 0x43C40000u, 0x10000u, 13, SLAMVP_NO_IRQ,                           \
    "line statistics, the example IP (tests/example_ip)")

/* The firmware's constants, from the table: SLAMVP_<ID>_BASE, SLAMVP_<ID>_SIZE,
 * SLAMVP_IRQ_<ID> (its first interrupt) and SLAMVP_IRQ_<ID>_2 (its second). */
#define SLAMVP_DEVICE_CONSTANTS(ID, name, base, size, irq, irq2, meaning) \
  static const uint32_t SLAMVP_##ID##_BASE = (base);                      \
  static const uint32_t SLAMVP_##ID##_SIZE = (size);                      \
  enum { SLAMVP_IRQ_##ID = (irq), SLAMVP_IRQ_##ID##_2 = (irq2) };
SLAMVP_DEVICES(SLAMVP_DEVICE_CONSTANTS)
#undef SLAMVP_DEVICE_CONSTANTS

#endif
