// A registered component's scenario side (no SystemC): its section, where
// the section sits, its defaults, the bus port its master drives, and the
// rules it adds. Its model side is in vp/periph/component.h. Each component
// defines NAME_section() in its folder; component_list.h lists them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "component_list.h"
#include "vp/config/document.h"

namespace vp {

struct Scenario;

struct ComponentSection {
  const char* name;    // its section key, device instance and memory-map name
  const char* parent;  // the scenario section it sits in: "platform" or "ips"
  const char* doc;
  std::unique_ptr<config::ComponentConfig> (*make_config)();
  // The bus port its AXI master drives (one master per port), or nullptr: no master.
  std::string (*bus_port)(const config::ComponentConfig& config) = nullptr;
  // Rules involving other sections (the camera's blanking, another device), or nullptr.
  void (*validate)(const Scenario& scenario, config::Problems& problems) = nullptr;
  // It takes the camera's video stream (camera.enabled: false refuses it).
  bool takes_camera_stream = false;
};

#define SLAMVP_DECLARE_SECTION(name) const ComponentSection& name##_section();
SLAMVP_COMPONENTS(SLAMVP_DECLARE_SECTION)
#undef SLAMVP_DECLARE_SECTION

// Every registered component, in component_list.h's order.
const std::vector<ComponentSection>& component_sections();

// For a section's make_config: a config struct T at its defaults.
template <class T>
std::unique_ptr<config::ComponentConfig> default_config() {
  return std::make_unique<config::ConfigOf<T>>();
}

// For a section's bus_port: the `port` key of config struct T.
template <class T>
std::string bus_port_of(const config::ComponentConfig& c) {
  return static_cast<const config::ConfigOf<T>&>(c).value.port;
}

// The section of a component whose AXI master drives the bus port in its
// config struct T's `port` (one section per T).
template <class T>
const ComponentSection& master_section(const char* name, const char* parent, const char* doc,
                                       bool takes_camera_stream = false) {
  static const ComponentSection section{
      name, parent, doc, default_config<T>, bus_port_of<T>, nullptr, takes_camera_stream};
  return section;
}

}  // namespace vp
