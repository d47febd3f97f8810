#include "trace.h"

#include <stdint.h>

#include "memory_map.h"
#include "tracemark/regs.h"

#define REG(offset) (*(volatile uint32_t*)(SLAMVP_TRACEMARK_BASE + (offset)))

static void send_name(const char* name) {
  for (; *name; ++name) REG(TRACEMARK_NAME) = (uint8_t)*name;
}

void trace_begin(unsigned id, const char* name) {
  send_name(name);
  REG(TRACEMARK_BEGIN) = id;
}

void trace_end(unsigned id) {
  REG(TRACEMARK_END) = id;
}

void trace_instant(unsigned id, const char* name) {
  send_name(name);
  REG(TRACEMARK_INSTANT) = id;
}
