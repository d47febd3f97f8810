#include "config.h"

#include "ip/hoofr_extract/core.h"
#include "ip/hoofr_extract/regs.h"
#include "ip/hoofr_extract/resources.h"
#include "vp/periph/simctrl/regs.h"
#include "vp/scenario/components.h"
#include "vp/scenario/scenario.h"
#include "vp/scenario/summary.h"

namespace vp::config {

void bind(Binder& b, HoofrExtractConfig& c) {
  b.value(field("enabled", c.enabled,
                "put the HOOFR extractor IP in the platform (camera stream in, records into the "
                "AXI DMA's S2MM channel)"));
  b.value(
      field("threshold", c.threshold, "FAST threshold t (THRESHOLD's reset value)").at_most(255));
  b.value(field("cells_x", c.cells_x, "cell columns of the bucketing grid").range(1, 255));
  b.value(field("cells_y", c.cells_y, "cell rows of the bucketing grid").range(1, 255));
  b.value(field("border", c.border,
                "pixels left out on every side (the descriptor's boxes reach 30 out, the "
                "integral one more)")
              .range(hoofr::kDescriptorReach + 1, 255));
  b.value(field("per_cell", c.per_cell,
                "corners a cell keeps, the first in raster order (its keypoint buffer slots)")
              .range(1, 64));
  b.value(field("top_k", c.top_k,
                "keypoints a cell keeps, the highest Hessian responses (TOP_K's reset value)")
              .range(1, 64));
  b.value(field("max_keypoints", c.max_keypoints,
                "keypoints sent per frame at most; later ones are dropped (MAX_KEYPOINTS's reset "
                "value)")
              .range(1, 65535));
  b.value(field("pipeline_latency", c.pipeline_latency,
                "pixel clocks from a cell row's last decision to its records in the buffer")
              .range(1, 4096));
  b.value(field("record_buffer", c.record_buffer,
                "the keypoint record buffer in front of the stream (the output FIFO)")
              .range(2 * HOOFR_RECORD_BYTES, 1 << 22));
}

}  // namespace vp::config

namespace vp {

namespace {
void validate(const Scenario& s, config::Problems& p) {
  const HoofrExtractConfig& c = s.device<HoofrExtractConfig>("hoofr_extract");
  if (!s.devices.enabled("dma"))
    p.add("ips.hoofr_extract.enabled",
          "the HOOFR extractor sends its keypoints into the AXI DMA's S2MM channel: set "
          "platform.dma.enabled");
  if (s.devices.enabled("fast_brief"))
    p.add("ips.hoofr_extract.enabled",
          "the AXI DMA's S2MM channel already takes ips.fast_brief's stream: enable one of them");
  if (c.top_k > c.per_cell)
    p.add("ips.hoofr_extract.top_k",
          std::to_string(c.top_k) + " is more than the cell keeps (ips.hoofr_extract.per_cell: " +
              std::to_string(c.per_cell) + ")");
  hoofr::Config grid;
  grid.cells_x = static_cast<int>(c.cells_x);
  grid.cells_y = static_cast<int>(c.cells_y);
  grid.border = static_cast<int>(c.border);
  const std::string problem = hoofr::grid_problem(static_cast<int>(s.camera.width),
                                                  static_cast<int>(s.camera.height), grid);
  if (!problem.empty()) p.add("camera.width", "the HOOFR extractor's cells: " + problem);
}

constexpr RegisterInfo kRegisters[] = {HOOFR_EXTRACT_REGISTERS(SLAMVP_REGISTER)};

std::string summary_line(const nlohmann::json& f) {
  using namespace summary;
  if (!has_number(f, {"keypoints_per_frame", "mean"})) return {};
  std::string text =
      printf_text("%.2f keypoints a frame", number(f, {"keypoints_per_frame", "mean"}));
  if (has_number(f, {"keypoints_in_memory_ms", "mean"}))
    text += printf_text(", in DDR %.3f ms after the frame's start",
                        number(f, {"keypoints_in_memory_ms", "mean"}));
  return text;
}
}  // namespace

const ComponentSection& hoofr_extract_section() {
  static const ComponentSection section{
      "hoofr_extract",
      "ips",
      "the HOOFR extractor IP (seed 000)",
      default_config<HoofrExtractConfig>,
      nullptr,
      validate,
      true,
      estimate_on_stream<HoofrExtractConfig, hoofr_extract::estimate>,
      {{"hoofr_extract",
        "HOOFR keypoints: hw (the HOOFR extractor IP) or sw (the same algorithm on the CPU, over "
        "the frame the VDMA wrote)",
        SIMCTRL_MAPPING_HOOFR_EXTRACT_SW}},
      summary_line,
      register_table(kRegisters, "ip/hoofr_extract/README.md")};
  return section;
}

}  // namespace vp
