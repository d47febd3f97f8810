// A registered component's scenario side (no SystemC): how it describes
// itself once, in its own folder. Its section (where it sits, its defaults,
// the rules it adds), the bus port its master drives, its FPGA resources,
// the software.mapping stages it runs in hardware, its line in the run
// summary and its register table. The platform, the FPGA fit check, the
// validator, sim control's MAPPING, the run summary and the register-table
// tests iterate over the registered components and name none. Its model
// side (the factory) is in vp/periph/component.h. Each component defines
// NAME_section() in its folder; component_list.h lists them.
#pragma once

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "component_list.h"
#include "vp/bus/register_info.h"
#include "vp/config/document.h"
#include "vp/fpga/fpga.h"

namespace vp {

struct Scenario;

// A stage of the vision pipeline that a component runs in hardware and the
// firmware can run on the CPU instead: software.mapping.NAME, hw or sw.
struct SoftwareStage {
  const char* name;
  const char* doc;  // the key's help text
  uint32_t sw_bit;  // sim control's MAPPING bit when sw (vp/periph/simctrl/regs.h)
};

// A register table and the README that shows it (from the source tree's root).
struct RegisterTable {
  const RegisterInfo* rows = nullptr;
  size_t count = 0;
  const char* readme = nullptr;
};
template <size_t N>
constexpr RegisterTable register_table(const RegisterInfo (&rows)[N], const char* readme) {
  return {rows, N, readme};
}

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
  // Its resources and fmax in the programmable logic (vp/fpga/fpga.h), or
  // nullptr: not an IP of the PL.
  IpEstimate (*estimate)(const Scenario& scenario, const config::ComponentConfig& config) = nullptr;
  // The software.mapping stages it runs (in this order in the scenario).
  std::vector<SoftwareStage> stages{};
  // Its run-summary line from its figures in metrics.json (`figures`: its
  // object there); empty: no line.
  std::string (*summary)(const nlohmann::json& figures) = nullptr;
  // Its register table (regs.h) and the README that shows it, for the
  // register-table tests.
  RegisterTable registers{};
};

#define SLAMVP_DECLARE_SECTION(name) const ComponentSection& name##_section();
SLAMVP_COMPONENTS(SLAMVP_DECLARE_SECTION)
#undef SLAMVP_DECLARE_SECTION

// Every registered component: component_list.h's in its order, then those
// registered by register_section, in the order they were.
const std::vector<ComponentSection>& component_sections();
// A component built outside the platform's libraries (a test's), after the
// listed ones; at static initialisation (SLAMVP_REGISTER_COMPONENT,
// vp/periph/component.h). Returns true.
bool register_section(const ComponentSection& section);

// For a section's make_config: a config struct T at its defaults.
template <class T>
std::unique_ptr<config::ComponentConfig> default_config() {
  return std::make_unique<config::ConfigOf<T>>();
}

// A component's config struct T.
template <class T>
const T& config_of(const config::ComponentConfig& c) {
  return static_cast<const config::ConfigOf<T>&>(c).value;
}

// For a section's estimate: an IP on the camera stream whose resources
// follow from its config, the line width and the pixel clock (resources.h).
uint64_t camera_width(const Scenario& s);
double pixel_clock_hz(const Scenario& s);
template <class T, IpEstimate (*Estimate)(const T&, uint64_t, double)>
IpEstimate estimate_on_stream(const Scenario& s, const config::ComponentConfig& c) {
  return Estimate(config_of<T>(c), camera_width(s), pixel_clock_hz(s));
}

// For a section's bus_port: the `port` key of config struct T.
template <class T>
std::string bus_port_of(const config::ComponentConfig& c) {
  return static_cast<const config::ConfigOf<T>&>(c).value.port;
}

}  // namespace vp
