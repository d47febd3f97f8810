#include "config.h"

#include "ip/fast_brief/regs.h"
#include "ip/fast_brief/resources.h"
#include "vp/periph/simctrl/regs.h"
#include "vp/scenario/components.h"
#include "vp/scenario/scenario.h"
#include "vp/scenario/summary.h"

namespace vp::config {

void bind(Binder& b, FastBriefConfig& c) {
  b.value(field("enabled", c.enabled,
                "put the FAST + BRIEF IP in the platform (camera stream in, records into the "
                "AXI DMA's S2MM channel)"));
  b.value(
      field("threshold", c.threshold, "FAST threshold t (THRESHOLD's reset value)").at_most(255));
  b.value(field("nms", c.nms, "3 x 3 non-maximum suppression (CONTROL.NMS's reset value)"));
  b.value(field("max_features", c.max_features,
                "features sent per frame at most; later ones are dropped (MAX_FEATURES's reset "
                "value)")
              .range(1, 65535));
  b.value(field("pipeline_latency", c.pipeline_latency,
                "pixel clocks from a feature's last window pixel to its record in the FIFO")
              .range(1, 1024));
  b.value(field("fifo", c.fifo, "the output FIFO in front of the stream").range(48, 1 << 20));
}

}  // namespace vp::config

namespace vp {

namespace {
void validate(const Scenario& s, config::Problems& p) {
  if (!s.devices.enabled("dma"))
    p.add("ips.fast_brief.enabled",
          "the FAST + BRIEF IP sends its features into the AXI DMA's S2MM channel: set "
          "platform.dma.enabled");
  // The last centre column and row are decided in the blanking after them.
  const CameraConfig& cam = s.camera;
  if (cam.h_total <= cam.width)
    p.add("camera.h_total", "the FAST + BRIEF IP needs a blanking pixel after each line");
  if (cam.v_total <= cam.height)
    p.add("camera.v_total", "the FAST + BRIEF IP needs a blanking line after each frame");
}

constexpr RegisterInfo kRegisters[] = {FAST_BRIEF_REGISTERS(SLAMVP_REGISTER)};

std::string summary_line(const nlohmann::json& f) {
  using namespace summary;
  if (!has_number(f, {"features_per_frame", "mean"})) return {};
  std::string text =
      printf_text("%.2f features a frame", number(f, {"features_per_frame", "mean"}));
  if (has_number(f, {"features_in_memory_ms", "mean"}))
    text += printf_text(", in DDR %.3f ms after the frame's start",
                        number(f, {"features_in_memory_ms", "mean"}));
  return text + printf_text(", %.0f dropped", number(f, {"dropped"}));
}
}  // namespace

const ComponentSection& fast_brief_section() {
  static const ComponentSection section{
      "fast_brief",
      "ips",
      "the FAST + BRIEF extractor IP (seed 001)",
      default_config<FastBriefConfig>,
      nullptr,
      validate,
      true,
      estimate_on_stream<FastBriefConfig, fast_brief::estimate>,
      {{"extract",
        "feature extraction: hw (the FAST + BRIEF IP) or sw (the same algorithm on the CPU, over "
        "the frame the VDMA wrote)",
        SIMCTRL_MAPPING_EXTRACT_SW}},
      summary_line,
      register_table(kRegisters, "ip/fast_brief/README.md")};
  return section;
}

}  // namespace vp
