/* Memory-mapped device registers: MMIO32(SLAMVP_<DEVICE>_BASE, <REGISTER>) is
 * the 32-bit register at that offset of the device (memory_map.h, regs.h). */
#ifndef SLAMVP_MMIO_H
#define SLAMVP_MMIO_H

#include <stdint.h>

#include "memory_map.h"

#define MMIO32(base, offset) (*(volatile uint32_t*)(uintptr_t)((base) + (offset)))

#endif
