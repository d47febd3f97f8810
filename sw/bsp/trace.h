/* Trace markers: firmware phases as named slices in trace.json. */
#ifndef SLAMVP_BSP_TRACE_H
#define SLAMVP_BSP_TRACE_H

void trace_begin(unsigned id, const char* name);
void trace_end(unsigned id);
void trace_instant(unsigned id, const char* name);

#endif
