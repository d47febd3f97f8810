#include "vdma_config.h"

#include "vp/periph/vdma/regs.h"
#include "vp/scenario/components.h"
#include "vp/scenario/scenario.h"
#include "vp/scenario/summary.h"

namespace vp::config {

void bind(Binder& b, VdmaConfig& c) {
  b.value(field("enabled", c.enabled, "put the VDMA in the platform, fed by the camera"));
  b.value(field("port", c.port, "the bus port (platform.bus.ports.N.name) its AXI master drives"));
  b.value(field("line_buffer", c.line_buffer,
                "stream FIFO in front of the AXI master; a line that does not fit is dropped")
              .range(64, 1 << 20));
  b.value(field("max_burst_beats", c.max_burst_beats, "longest write burst, in data beats")
              .range(1, 256));
  b.value(field("outstanding", c.outstanding, "writes in flight at most").range(1, 64));
  b.value(field("stop_on_geometry_error", c.stop_on_geometry_error,
                "a frame not of the programmed HSIZE x VSIZE (SOF/EOL early or late) ends the run "
                "naming both sizes; false: VDMASR's error bits and ErrIrq only"));
}

}  // namespace vp::config

namespace vp::config {
void bind(Binder& b, DepthVdmaConfig& c) {
  bind(b, static_cast<VdmaConfig&>(c));
}
}  // namespace vp::config

namespace vp {
namespace {
void validate_depth(const Scenario& s, config::Problems& p) {
  const std::string& kind = s.camera.source.kind;
  if (kind != "synthetic" && kind != "tum")
    p.add("platform.depth_vdma.enabled",
          "the depth stream needs a camera source with depth (synthetic or tum), not " + kind);
}

constexpr RegisterInfo kRegisters[] = {VDMA_REGISTERS(SLAMVP_REGISTER)};

std::string summary_line(const nlohmann::json& f) {
  using namespace summary;
  if (!has_number(f, {"frames"})) return {};
  std::string text = printf_text("%.0f frames written, %.0f lines dropped", number(f, {"frames"}),
                                 number(f, {"dropped_lines"}));
  if (has_number(f, {"mm2s_frames"}))
    text += printf_text("; %.0f frames read out, least line margin %.3f ns",
                        number(f, {"mm2s_frames"}), number(f, {"mm2s_min_lead_ns"}));
  return text;
}
}  // namespace
}  // namespace vp

const vp::ComponentSection& vp::depth_vdma_section() {
  // Its registers are the VDMA's, shown in the VDMA's README.
  static const ComponentSection section{
      "depth_vdma",
      "platform",
      "a second AXI VDMA write channel: the RGB-D camera's depth stream (16-bit) into DDR",
      default_config<DepthVdmaConfig>,
      bus_port_of<DepthVdmaConfig>,
      validate_depth,
      true,
      nullptr,
      {},
      summary_line};
  return section;
}

const vp::ComponentSection& vp::vdma_section() {
  static const ComponentSection section{"vdma",
                                        "platform",
                                        "the AXI VDMA write channel: camera frames into DDR",
                                        default_config<VdmaConfig>,
                                        bus_port_of<VdmaConfig>,
                                        nullptr,
                                        true,
                                        nullptr,
                                        {},
                                        summary_line,
                                        register_table(kRegisters, "vp/periph/vdma/README.md")};
  return section;
}
