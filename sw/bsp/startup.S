/* Reset and exception vectors, per-mode stacks, VFP/NEON enable, .bss clear,
 * the static constructors (.init_array, C++), then main(); main's return
 * value is the exit code. The image is loaded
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
    /* Static constructors, in order (no _init: -nostartfiles). */
    ldr r4, =__init_array_start
    ldr r5, =__init_array_end
2:  cmp r4, r5
    bhs 3f
    ldr r3, [r4], #4
    blx r3
    b 2b
3:  bl main
    bl _exit                       /* never returns */

    /* Unexpected exceptions end the run with a recognisable code. */
    .weak _undefined, _svc, _prefetch_abort, _data_abort, _fiq
_undefined:      mov r0, #0xE1; b _exit
_svc:            mov r0, #0xE2; b _exit
_prefetch_abort: mov r0, #0xE3; b _exit
_data_abort:     mov r0, #0xE4; b _exit
_fiq:            mov r0, #0xE6; b _exit

    /* IRQ, nestable: the return state (LR_irq, SPSR_irq) goes onto the SVC
     * stack and the handler runs in SVC mode, so a more urgent interrupt taken
     * while it runs (gic_dispatch unmasks IRQs) cannot overwrite it. Saved:
     * the caller-saved core registers, LR_svc, and the VFP/NEON caller-saved
     * registers (d0-d7, d16-d31) and FPSCR the C handler may use. */
    .global _irq
_irq:
    sub lr, lr, #4                 /* the interrupted instruction */
    srsdb sp!, #0x13               /* push LR_irq and SPSR_irq onto the SVC stack */
    cps #0x13
    push {r0-r3, r12, lr}          /* lr: the interrupted code's LR_svc */
    and r1, sp, #4                 /* 8-byte align the stack for C */
    sub sp, sp, r1
    vpush {d0-d7}
    vpush {d16-d31}
    vmrs r0, fpscr
    push {r0, r1}
    bl gic_dispatch
    pop {r0, r1}
    vmsr fpscr, r0
    vpop {d16-d31}
    vpop {d0-d7}
    add sp, sp, r1
    pop {r0-r3, r12, lr}
    rfeia sp!                      /* PC and CPSR back: resume the interrupted code */
