// The C++ view of memory_map.h: the bus windows and the devices as arrays,
// for the router (a window per device), the CPU (its MMIO windows) and tools.
#pragma once

#include <cstdint>
#include <string>

#include "memory_map.h"

namespace vp {

struct BusWindow {
  const char* id;
  const char* name;
  uint64_t base, size;
  const char* meaning;
};

struct DeviceWindow {
  const char* id;
  const char* name;  // the device's instance name
  uint64_t base, size;
  int irq, irq2;  // GIC-lite inputs of its interrupt outputs (SLAMVP_NO_IRQ: none)
  const char* meaning;
};

#define SLAMVP_BUS_WINDOW_ENTRY(ID, name, base, size, meaning) \
  BusWindow{#ID, name, base, size, meaning},
#define SLAMVP_DEVICE_ENTRY(ID, name, base, size, irq, irq2, meaning) \
  DeviceWindow{#ID, name, base, size, irq, irq2, meaning},
inline constexpr BusWindow kBusWindows[] = {SLAMVP_BUS_WINDOWS(SLAMVP_BUS_WINDOW_ENTRY)};
inline constexpr DeviceWindow kDeviceWindows[] = {SLAMVP_DEVICES(SLAMVP_DEVICE_ENTRY)};
#undef SLAMVP_BUS_WINDOW_ENTRY
#undef SLAMVP_DEVICE_ENTRY

// The device called `name` (throws std::out_of_range if the map has none).
const DeviceWindow& device_window(const std::string& name);

}  // namespace vp
