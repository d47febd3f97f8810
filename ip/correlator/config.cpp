#include "config.h"

#include "ip/correlator/popcount.h"
#include "ip/correlator/regs.h"
#include "ip/correlator/resources.h"
#include "vp/periph/simctrl/regs.h"
#include "vp/scenario/components.h"
#include "vp/scenario/scenario.h"
#include "vp/scenario/summary.h"

namespace vp::config {

void bind(Binder& b, CorrelatorConfig& c) {
  b.value(field("enabled", c.enabled,
                "put the BRIEF correlator IP in the platform (camera stream in)"));
  b.value(field("n", c.n, "correlator cores (the paper's 20)").range(1, 64));
  b.value(choice("popcount", c.popcount, {"adder_tree", "lut6", "bram"},
                 "128-bit popcount: adder_tree (7 stages, 150.921 MHz), lut6 (5 stages, "
                 "160.436 MHz), bram (3 stages, 140 MHz)"));
  b.value(field("scheduler", c.scheduler,
                "let a core serve several windows that share no row (more slots than cores)"));
  b.value(field("allow_overclock", c.allow_overclock,
                "a pixel clock above the popcount's fmax is a warning instead of an error"));
}

}  // namespace vp::config

namespace vp {

namespace {
void validate(const Scenario& s, config::Problems& p) {
  const CorrelatorConfig& c = s.device<CorrelatorConfig>("correlator");
  const CameraConfig& cam = s.camera;
  // Descriptors of the last columns and lines are formed in the blanking.
  if (cam.h_total < cam.width + 4)
    p.add("camera.h_total", "the correlator needs 4 blanking pixels after each line");
  if (cam.v_total < cam.height + 4)
    p.add("camera.v_total", "the correlator needs 4 blanking lines after each frame");
  const correlator::PopcountVariant* v = correlator::popcount_variant(c.popcount);
  if (v && static_cast<double>(cam.pclk_hz.hz) > v->fmax_hz && !c.allow_overclock)
    p.add("camera.pclk_hz", format_frequency(cam.pclk_hz) + " is above the correlator's fmax " +
                                format_frequency(Frequency{static_cast<uint64_t>(v->fmax_hz)}) +
                                " (ips.correlator.popcount: " + v->name +
                                "); ips.correlator.allow_overclock makes it a warning");
}

constexpr RegisterInfo kRegisters[] = {CORR_REGISTERS(SLAMVP_REGISTER)};

std::string summary_line(const nlohmann::json& f) {
  using namespace summary;
  if (!has_number(f, {"active_per_frame", "mean"})) return {};
  std::string text = printf_text("%.2f windows a frame", number(f, {"active_per_frame", "mean"}));
  if (has_number(f, {"result_time_ms", "mean"}))
    text += printf_text(", results %.3f ms after the frame's start",
                        number(f, {"result_time_ms", "mean"}));
  return text;
}
}  // namespace

const ComponentSection& correlator_section() {
  static const ComponentSection section{
      "correlator",
      "ips",
      "the N-core BRIEF correlator IP (seed 001)",
      default_config<CorrelatorConfig>,
      nullptr,
      validate,
      true,
      estimate_on_stream<CorrelatorConfig, correlator::estimate>,
      {{"correlate",
        "descriptor search in windows: hw (the correlator IP) or sw (the CPU, over the frame the "
        "VDMA wrote)",
        SIMCTRL_MAPPING_CORRELATE_SW}},
      summary_line,
      register_table(kRegisters, "ip/correlator/README.md")};
  return section;
}

}  // namespace vp
