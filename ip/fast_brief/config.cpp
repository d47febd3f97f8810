#include "config.h"

#include "vp/scenario/components.h"
#include "vp/scenario/scenario.h"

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
}  // namespace

const ComponentSection& fast_brief_section() {
  static const ComponentSection section{"fast_brief",
                                        "ips",
                                        "the FAST + BRIEF extractor IP (seed 001)",
                                        default_config<FastBriefConfig>,
                                        nullptr,
                                        validate,
                                        true};
  return section;
}

}  // namespace vp
