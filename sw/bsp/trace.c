#include "trace.h"

#include <stdint.h>

#include "mmio.h"
#include "tracemark/regs.h"


static void send_name(const char* name) {
  for (; *name; ++name) MMIO32(SLAMVP_TRACEMARK_BASE, TRACEMARK_NAME) = (uint8_t)*name;
}

void trace_begin(unsigned id, const char* name) {
  send_name(name);
  MMIO32(SLAMVP_TRACEMARK_BASE, TRACEMARK_BEGIN) = id;
}

void trace_end(unsigned id) {
  MMIO32(SLAMVP_TRACEMARK_BASE, TRACEMARK_END) = id;
}

void trace_instant(unsigned id, const char* name) {
  send_name(name);
  MMIO32(SLAMVP_TRACEMARK_BASE, TRACEMARK_INSTANT) = id;
}
