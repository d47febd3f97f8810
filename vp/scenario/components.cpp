#include "components.h"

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

bool register_section(const ComponentSection& section) {
  registry().push_back(section);
  return true;
}

}  // namespace vp
