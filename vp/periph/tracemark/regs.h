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

#endif
