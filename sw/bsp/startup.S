/* Reset and exception vectors, per-mode stacks, VFP/NEON enable, .bss clear,
 * then main(); main's return value is the exit code. The image is loaded
 * whole (the .data load address is its run address), so nothing is copied. */
    .syntax unified
    .arm
    .section .vectors, "ax"
    .global _vectors
_vectors:
    ldr pc, =_start            /* reset */
    ldr pc, =_undefined        /* undefined instruction */
    ldr pc, =_svc              /* supervisor call */
    ldr pc, =_prefetch_abort
    ldr pc, =_data_abort
    nop                        /* reserved */
    ldr pc, =_irq
    ldr pc, =_fiq

    .text
    .global _start
_start:
    /* Vectors at the start of the image. */
    ldr r0, =_vectors
    mcr p15, 0, r0, c12, c0, 0     /* VBAR */
    /* A stack per mode, interrupts masked. */
    cps #0x1B                      /* undefined */
    ldr sp, =__stack_und
    cps #0x17                      /* abort */
    ldr sp, =__stack_abt
    cps #0x12                      /* IRQ */
    ldr sp, =__stack_irq
    cps #0x13                      /* supervisor: where main runs */
    ldr sp, =__stack_svc
    /* VFP/NEON: full access to cp10/cp11, then FPEXC.EN. */
    mrc p15, 0, r0, c1, c0, 2
    orr r0, r0, #(0xF << 20)
    mcr p15, 0, r0, c1, c0, 2
    isb
    mov r0, #0x40000000
    vmsr fpexc, r0
    /* Clear .bss. */
    ldr r0, =__bss_start
    ldr r1, =__bss_end
    mov r2, #0
1:  cmp r0, r1
    strlo r2, [r0], #4
    blo 1b
    bl main
    bl _exit                       /* never returns */

    /* Unexpected exceptions end the run with a recognisable code. */
    .weak _undefined, _svc, _prefetch_abort, _data_abort, _fiq
_undefined:      mov r0, #0xE1; b _exit
_svc:            mov r0, #0xE2; b _exit
_prefetch_abort: mov r0, #0xE3; b _exit
_data_abort:     mov r0, #0xE4; b _exit
_fiq:            mov r0, #0xE6; b _exit

    /* IRQ: save the caller-saved registers (and the VFP ones the C handler
     * may use), dispatch through the GIC, return to the interrupted code. */
    .global _irq
_irq:
    push {r0-r3, r12, lr}
    vpush {d0-d7}
    vmrs r0, fpscr
    push {r0, r1}                  /* keep the stack 8-byte aligned */
    bl gic_dispatch
    pop {r0, r1}
    vmsr fpscr, r0
    vpop {d0-d7}
    pop {r0-r3, r12, lr}
    subs pc, lr, #4
