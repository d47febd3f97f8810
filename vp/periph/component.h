// The model side of a registered component (its scenario side is
// vp/scenario/components.h): a factory that builds its device from its
// config, given what the platform offers a component. The platform builds
// every enabled component in component_list.h's order, maps each at its
// memory-map window on the CPU's bus and wires its interrupts to the GIC.
#pragma once

#include <memory>
#include <string>
#include <tlm>
#include <vector>

#include "vp/bus/device.h"
#include "vp/camera/video_stream.h"
#include "vp/scenario/components.h"
#include "vp/scenario/scenario.h"

namespace vp {

struct Mm2sVideo;  // vp/periph/vdma/vdma.h

class PlatformContext {
 public:
  virtual ~PlatformContext() = default;
  virtual const Services& services() const = 0;
  virtual const Scenario& scenario() const = 0;
  // The camera's stream into `sink`, after the sinks subscribed before.
  virtual void subscribe_to_camera(VideoSink& sink) = 0;
  // The camera's depth stream (16-bit pixels, the same timing) into `sink`.
  virtual void subscribe_to_camera_depth(VideoSink& sink) = 0;
  // camera.delivery: memory: the stream the VDMA's read channel is to send
  // (its timing and the frame store's frames); nullptr with a live camera.
  virtual const Mm2sVideo* memory_video() const = 0;
  // A bus master onto the bus port `port` (checked by the protocol checker
  // with run.protocol_checks), named `master` in bus.masters.
  virtual void attach_master(tlm::tlm_initiator_socket<>& socket, const std::string& port,
                             const std::string& master) = 0;
  virtual unsigned port_bytes(const std::string& port) const = 0;
  // An enabled component built before this one, or nullptr.
  virtual Device* device(const std::string& name) const = 0;
};

using ComponentFactory = std::unique_ptr<Device> (*)(PlatformContext& platform,
                                                     const config::ComponentConfig& config);

// Each component defines make_NAME in its folder.
#define SLAMVP_DECLARE_FACTORY(name) \
  std::unique_ptr<Device> make_##name(PlatformContext&, const config::ComponentConfig&);
SLAMVP_COMPONENTS(SLAMVP_DECLARE_FACTORY)
#undef SLAMVP_DECLARE_FACTORY

struct ComponentFactoryEntry {
  std::string name;
  ComponentFactory make;
};
// Every registered component's factory, in component_sections()'s order.
const std::vector<ComponentFactoryEntry>& component_factories();
// A component built outside the platform's libraries: its section and its
// factory, after the listed ones. Returns true.
bool register_component(const ComponentSection& section, ComponentFactory make);

// Registers component NAME (NAME_section(), make_NAME) from a source file
// of its own that is linked into the executable (a static library would
// drop it): how a test or a plugin adds an IP without component_list.h.
#define SLAMVP_REGISTER_COMPONENT(name)                         \
  [[maybe_unused]] static const bool slamvp_registered_##name = \
      ::vp::register_component(::vp::name##_section(), ::vp::make_##name)

}  // namespace vp
