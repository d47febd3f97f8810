#include "component.h"

namespace vp {

namespace {
std::vector<ComponentFactoryEntry>& registry() {
#define SLAMVP_FACTORY(name) {#name, make_##name},
  static std::vector<ComponentFactoryEntry> factories{SLAMVP_COMPONENTS(SLAMVP_FACTORY)};
#undef SLAMVP_FACTORY
  return factories;
}
}  // namespace

const std::vector<ComponentFactoryEntry>& component_factories() {
  return registry();
}

bool register_component(const ComponentSection& section, ComponentFactory make) {
  register_section(section);
  registry().push_back({section.name, make});
  return true;
}

}  // namespace vp
