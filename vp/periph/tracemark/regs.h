/* Trace marker: firmware phases as named slices on the CPU track of
 * trace.json. Write a name a character at a time to NAME, then its id to
 * BEGIN (or INSTANT); write the id to END to close the slice. */
#ifndef SLAMVP_TRACEMARK_REGS_H
#define SLAMVP_TRACEMARK_REGS_H

#define TRACEMARK_NAME 0x00u    /* write: append one character to the pending name */
#define TRACEMARK_BEGIN 0x04u   /* write id: open a slice named by the pending name */
#define TRACEMARK_END 0x08u     /* write id: close the open slice with this id */
#define TRACEMARK_INSTANT 0x0Cu /* write id: an instant event named by the pending name */
#define TRACEMARK_OPEN 0x10u    /* read: how many slices are open */

/* The register table: name, offset, count, stride, access, reset, mask,
 * meaning (the columns and rules: vp/bus/register_bank.h). */
#define TRACEMARK_REGISTERS(R)                                                               \
  R(NAME, TRACEMARK_NAME, 1, 0, WO, 0, 0, "append a character to the pending name")          \
  R(BEGIN, TRACEMARK_BEGIN, 1, 0, WO, 0, 0, "open slice `id` named by the pending name")     \
  R(END, TRACEMARK_END, 1, 0, WO, 0, 0, "close slice `id`")                                  \
  R(INSTANT, TRACEMARK_INSTANT, 1, 0, WO, 0, 0, "an instant `id` named by the pending name") \
  R(OPEN, TRACEMARK_OPEN, 1, 0, RO, 0, 0, "slices open")

#endif
