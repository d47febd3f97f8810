#include "config.h"

#include "tests/example_ip/regs.h"
#include "vp/fpga/blocks.h"
#include "vp/scenario/components.h"
#include "vp/scenario/scenario.h"
#include "vp/scenario/summary.h"

namespace vp::config {

void bind(Binder& b, LineStatsConfig& c) {
  b.value(field("enabled", c.enabled,
                "put the line-statistics IP in the platform (camera stream in, a record a line "
                "into DDR)"));
  b.value(field("port", c.port, "the bus port (platform.bus.ports.N.name) its AXI master drives"));
  b.value(address("base", c.base, "BASE's reset value: the DDR address of the record ring"));
  b.value(field("ring", c.ring, "frames the ring holds").range(1, 64));
  b.value(field("pipeline_latency", c.pipeline_latency,
                "pixel clocks from a line's last pixel to its record's write")
              .range(1, 1024));
  b.value(field("outstanding", c.outstanding, "writes in flight at most").range(1, 16));
}

}  // namespace vp::config

namespace vp {

namespace {
void validate(const Scenario& s, config::Problems& p) {
  const LineStatsConfig& c = s.device<LineStatsConfig>("line_stats");
  const DdrConfig& ddr = s.platform.ddr;
  const uint64_t bytes = c.ring * s.camera.height * sizeof(line_stats_record);
  if (c.base % 16 != 0 || c.base < ddr.base || c.base + bytes > ddr.base + ddr.size.bytes)
    p.add("ips.line_stats.base", "the ring (" + std::to_string(bytes) +
                                     " bytes: ips.line_stats.ring x camera.height x " +
                                     "16) must lie 16-byte aligned inside DDR");
}

constexpr RegisterInfo kRegisters[] = {LINE_STATS_REGISTERS(SLAMVP_REGISTER)};

// Ours: a byte comparator and a multiplexer for each of min and max, a
// 32-bit accumulator and counter, the AXI4-Lite slave and the AXI master.
IpEstimate estimate(const Scenario& s, const config::ComponentConfig&) {
  using namespace fpga;
  IpEstimate e;
  e.ip = "line_stats";
  e.add("min_max", {2 * (kLutsPerByteCompare + kLutsPerByteMux), 16, 0, 0});
  e.add("sum", {2 * 32 * kLutsPerAdderBit, 64, 0, 0});
  e.add("registers", kAxiLiteSlave);
  e.add("master", kAxiMaster);
  e.fmax_hz = 150.921e6;
  e.fmax_basis = "ours: the correlator's adder tree, a 32-bit carry chain a stage";
  e.clock_hz = static_cast<double>(s.camera.pclk_hz.hz);
  e.clock_key = "camera.pclk_hz";
  return e;
}

std::string summary_line(const nlohmann::json& f) {
  using namespace summary;
  if (!has_number(f, {"records"})) return {};
  return printf_text("%.0f line records, %.0f frames", number(f, {"records"}),
                     number(f, {"frames"}));
}
}  // namespace

const ComponentSection& line_stats_section() {
  static const ComponentSection section{"line_stats",
                                        "ips",
                                        "the line-statistics IP (the example of adding an IP)",
                                        default_config<LineStatsConfig>,
                                        bus_port_of<LineStatsConfig>,
                                        validate,
                                        true,
                                        estimate,
                                        {},
                                        summary_line,
                                        register_table(kRegisters, "tests/example_ip/README.md")};
  return section;
}

}  // namespace vp
