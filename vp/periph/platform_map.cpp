#include "platform_map.h"

#include <stdexcept>

namespace vp {

const DeviceWindow& device_window(const std::string& name) {
  for (const DeviceWindow& d : kDeviceWindows)
    if (name == d.name) return d;
  throw std::out_of_range("the memory map (vp/periph/memory_map.h) has no device '" + name + "'");
}

}  // namespace vp
