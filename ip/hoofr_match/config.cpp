#include "config.h"

#include "ip/hoofr_extract/config.h"
#include "ip/hoofr_extract/regs.h"
#include "ip/hoofr_match/regs.h"
#include "ip/hoofr_match/resources.h"
#include "vp/periph/simctrl/regs.h"
#include "vp/scenario/components.h"
#include "vp/scenario/scenario.h"
#include "vp/scenario/summary.h"

namespace vp::config {

void bind(Binder& b, HoofrMatchConfig& c) {
  b.value(field("enabled", c.enabled,
                "put the HOOFR matcher IP in the platform (its AXI master reads keypoint tables "
                "and writes results)"));
  b.value(field("port", c.port, "the bus port (platform.bus.ports.N.name) its AXI master drives"));
  b.value(field("clock", c.clock, "the matcher's clock: lanes and AXI master").range(1e6, 1e9));
  b.value(field("lanes", c.lanes,
                "matching lanes, each a share of the queries and one 256-bit XOR + popcount per "
                "clock")
              .range(1, 64));
  b.value(field("staging", c.staging,
                "on-chip buffer of a pass's descriptors (queries and their candidate cell rows)")
              .range(1024, 1 << 24));
  b.value(
      field("max_burst_beats", c.max_burst_beats, "longest burst, in data beats").range(1, 256));
  b.value(field("outstanding", c.outstanding, "transactions in flight at most").range(1, 64));
  b.value(field("query_setup_cycles", c.query_setup_cycles,
                "clocks a lane spends per query before its first comparison")
              .range(0, 1024));
  b.value(field("pipeline_depth", c.pipeline_depth,
                "clocks from a lane's last comparison to its result (XOR, popcount, compare)")
              .range(1, 1024));
}

}  // namespace vp::config

namespace vp {

// The staging needs a cell row of queries and the three cell rows of their
// candidates at the extractor's fullest: 4 x cells_x x per_cell descriptors.
uint64_t hoofr_match_worst_row_bytes(uint64_t cells_x, uint64_t per_cell) {
  return 4 * cells_x * per_cell * HOOFR_DESCRIPTOR_BYTES;
}

namespace {
void validate(const Scenario& s, config::Problems& p) {
  const HoofrMatchConfig& c = s.device<HoofrMatchConfig>("hoofr_match");
  const HoofrExtractConfig& e = s.device<HoofrExtractConfig>("hoofr_extract");
  const uint64_t needed = hoofr_match_worst_row_bytes(e.cells_x, e.per_cell);
  if (c.staging.bytes < needed)
    p.add("ips.hoofr_match.staging",
          format_byte_size(c.staging) +
              " cannot hold a full cell row of queries and its three rows " +
              "of candidates (4 x " + std::to_string(e.cells_x) + " cells x " +
              std::to_string(e.per_cell) + " keypoints x 32 bytes = " + std::to_string(needed) +
              " bytes)");
}

constexpr RegisterInfo kRegisters[] = {HOOFR_MATCH_REGISTERS(SLAMVP_REGISTER)};

std::string summary_line(const nlohmann::json& f) {
  using namespace summary;
  if (!has_number(f, {"match_time_ms", "mean"})) return {};
  std::string text = printf_text("%.3f ms a command", number(f, {"match_time_ms", "mean"}));
  if (has_number(f, {"cycles_per_match"}))
    text += printf_text(", %.3f cycles a match", number(f, {"cycles_per_match"}));
  return text;
}
}  // namespace

const ComponentSection& hoofr_match_section() {
  static const ComponentSection section{
      "hoofr_match",
      "ips",
      "the HOOFR matcher IP (seed 000)",
      default_config<HoofrMatchConfig>,
      bus_port_of<HoofrMatchConfig>,
      validate,
      false,
      [](const Scenario&, const config::ComponentConfig& c) {
        return hoofr_match::estimate(config_of<HoofrMatchConfig>(c));
      },
      {{"hoofr_match",
        "HOOFR matching against the previous frame: hw (the HOOFR matcher IP) or sw (the same "
        "on the CPU)",
        SIMCTRL_MAPPING_HOOFR_MATCH_SW}},
      summary_line,
      register_table(kRegisters, "ip/hoofr_match/README.md")};
  return section;
}

}  // namespace vp
