// Rules that involve more than one key (a traffic region must lie in DDR, a
// frame rate must fit the video timing, ...). Each problem is a line in the
// loader's format, located at the key that has to change.
#pragma once

#include <string>
#include <vector>

#include "scenario.h"

namespace vp::config {

std::vector<std::string> validate(const Scenario& scenario);

// software.firmware as a file: an app name is SLAMVP_FIRMWARE_DIR/NAME.elf,
// anything with a '/' or ending in .elf a path relative to the scenario file.
// Empty when no firmware is set.
std::string firmware_path(const Scenario& scenario);

}  // namespace vp::config
