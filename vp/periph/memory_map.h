/* The platform's physical memory map, shared by the models and the firmware
 * (plain C). DDR and the Zynq-7020 peripherals sit where the Zynq puts them;
 * the simulation-only devices (sim control) use a range the Zynq leaves free. */
#ifndef SLAMVP_MEMORY_MAP_H
#define SLAMVP_MEMORY_MAP_H

#define SLAMVP_DDR_BASE 0x00000000u
#define SLAMVP_FIRMWARE_BASE 0x00100000u /* firmware image, vectors first */
#define SLAMVP_FIRMWARE_SIZE 0x01F00000u /* 31 MiB: code, data, heap, stacks */

#define SLAMVP_UART1_BASE 0xE0001000u   /* Zynq UART1 (the ZedBoard's USB-UART) */
#define SLAMVP_GTIMER_BASE 0xF8F00200u /* Cortex-A9 MPCore global timer */
#define SLAMVP_GIC_BASE 0xF8F01000u    /* GIC-lite, where the Zynq's GIC distributor sits */
#define SLAMVP_SIMCTRL_BASE 0xE00F0000u /* simulation control: exit code */
#define SLAMVP_TRACEMARK_BASE 0xE00F1000u /* trace marker: firmware phases in trace.json */

/* Programmable logic, behind M_AXI_GP0 (0x40000000-0x7FFFFFFF), at the
 * addresses Vivado gives these IPs by default. */
#define SLAMVP_PL_BASE 0x40000000u
#define SLAMVP_PL_SIZE 0x40000000u
#define SLAMVP_AXI_DMA_BASE 0x40400000u /* AXI DMA */
#define SLAMVP_VDMA_BASE 0x43000000u    /* AXI VDMA */
#define SLAMVP_FAST_BRIEF_BASE 0x43C00000u /* FAST + BRIEF extractor (a custom AXI4-Lite IP) */
#define SLAMVP_CORRELATOR_BASE 0x43C10000u /* BRIEF correlator (the next custom IP) */

/* GIC-lite inputs of the PL's interrupts (the Zynq's IRQ_F2P lines; GIC-lite
 * numbers them from 0, the peripherals' private timer interrupt is 27). */
#define SLAMVP_IRQ_VDMA_S2MM 4u
#define SLAMVP_IRQ_DMA_MM2S 5u
#define SLAMVP_IRQ_DMA_S2MM 6u
#define SLAMVP_IRQ_FAST_BRIEF 7u
#define SLAMVP_IRQ_CORRELATOR 8u

#endif
