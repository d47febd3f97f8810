#include "components.h"

#include "scenario.h"

namespace vp {

namespace {
std::vector<ComponentSection>& registry() {
#define SLAMVP_SECTION(name) name##_section(),
  static std::vector<ComponentSection> sections{SLAMVP_COMPONENTS(SLAMVP_SECTION)};
#undef SLAMVP_SECTION
  return sections;
}
}  // namespace

const std::vector<ComponentSection>& component_sections() {
  return registry();
}

uint64_t camera_width(const Scenario& s) {
  return s.camera.width;
}

double pixel_clock_hz(const Scenario& s) {
  return static_cast<double>(s.camera.pclk_hz.hz);
}

bool register_section(const ComponentSection& section) {
  registry().push_back(section);
  return true;
}

}  // namespace vp
