#include "components.h"

namespace vp {

const std::vector<ComponentSection>& component_sections() {
#define SLAMVP_SECTION(name) name##_section(),
  static const std::vector<ComponentSection> sections{SLAMVP_COMPONENTS(SLAMVP_SECTION)};
#undef SLAMVP_SECTION
  return sections;
}

}  // namespace vp
