#include "model.h"

#include <cstring>

#include "vp/periph/axi_dma/axi_dma.h"
#include "vp/periph/component.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {FAST_BRIEF_REGISTERS(SLAMVP_REGISTER)};
constexpr RecordInterrupts kInterrupts{FAST_BRIEF_IRQ_FRAME, FAST_BRIEF_CONTROL_IRQ_FRAME,
                                       FAST_BRIEF_IRQ_OVERFLOW, FAST_BRIEF_CONTROL_IRQ_OVERFLOW};
}  // namespace

FastBriefIp::FastBriefIp(sc_core::sc_module_name name, const Services& services,
                         const FastBriefConfig& config, const CameraConfig& camera)
    : Device(name, services, kRegisters),
      output(config.fifo.bytes),
      config_(config),
      extractor_(static_cast<int>(camera.width), static_cast<int>(camera.height)),
      control_(regs_.at(FAST_BRIEF_CONTROL)),
      threshold_(regs_.at(FAST_BRIEF_THRESHOLD)),
      max_features_(regs_.at(FAST_BRIEF_MAX_FEATURES)),
      irq_status_(regs_.at(FAST_BRIEF_IRQ_STATUS)),
      last_features_(regs_.at(FAST_BRIEF_FEATURES)),
      last_dropped_(regs_.at(FAST_BRIEF_DROPPED)),
      last_lost_(regs_.at(FAST_BRIEF_LOST)),
      last_frame_(regs_.at(FAST_BRIEF_FRAME_ID)),
      frames_done_(regs_.at(FAST_BRIEF_FRAMES)),
      track_(track("frames")),
      records_("records", basename(), services, output, camera.h_total, config.pipeline_latency,
               {"features", "features_per_frame", "features_in_memory_ms", "max_fifo_bytes",
                "t_features_ns", "features"},
               wave("busy"), hooks()) {
  static_assert(sizeof(fast_brief_record) == FAST_BRIEF_RECORD_BYTES, "record layout");
  // The scenario's ips.fast_brief sets what the registers hold after reset.
  regs_.set_reset_value(FAST_BRIEF_CONTROL, config.nms ? FAST_BRIEF_CONTROL_NMS : 0u);
  regs_.set_reset_value(FAST_BRIEF_THRESHOLD, static_cast<uint32_t>(config.threshold));
  regs_.set_reset_value(FAST_BRIEF_MAX_FEATURES, static_cast<uint32_t>(config.max_features));
  regs_.compute(FAST_BRIEF_STATUS, [this](const RegisterEvent&) {
    return status_flags_ | (records_.busy() ? FAST_BRIEF_STATUS_BUSY : 0u) |
           (records_.skipped() ? FAST_BRIEF_STATUS_SKIPPED : 0u);
  });
}

FastBriefIp::Records::Hooks FastBriefIp::hooks() {
  Records::Hooks h;
  h.raise = [this](RecordEvent e) {
    raise_record_event(e, kInterrupts, irq_status_, control_, irq);
  };
  h.seal_end = [](fast_brief_record& r, const Records::Frame& f) {
    r.flags = static_cast<uint16_t>((f.dropped ? FAST_BRIEF_END_OVERFLOW : 0u) |
                                    (f.lost ? FAST_BRIEF_END_LOST : 0u));
    r.u.end.frame = static_cast<uint32_t>(f.number);
    r.u.end.features = f.sent;
    r.u.end.dropped = f.dropped;
    r.u.end.lost = f.lost;
  };
  h.frame_entered = [this](const Records::Frame& f) {
    last_features_ = f.sent;
    last_dropped_ = f.dropped;
    last_lost_ = f.lost;
    last_frame_ = static_cast<uint32_t>(f.number);
    status_flags_ =
        (f.dropped ? FAST_BRIEF_STATUS_OVERFLOW : 0u) | (f.lost ? FAST_BRIEF_STATUS_LOST : 0u);
    ++frames_done_;
  };
  h.list_in_memory = [this](const Records::Frame& f, const sc_core::sc_time& at) {
    tracer_.complete(TraceCategory::Ip, track_, "frame " + std::to_string(f.number), f.start, at,
                     {{"features", static_cast<uint64_t>(f.sent)},
                      {"dropped", static_cast<uint64_t>(f.dropped)},
                      {"lost", static_cast<uint64_t>(f.lost)}});
  };
  return h;
}

void FastBriefIp::start_frame(const VideoBeat& beat) {
  // ENABLE, NMS, THRESHOLD and MAX_FEATURES are taken at the start of frame.
  if (!(control_ & FAST_BRIEF_CONTROL_ENABLE)) {
    records_.abandon_frame();
    return;
  }
  if (!records_.begin_frame(beat, max_features_)) return;
  extractor_.start_frame(static_cast<int>(threshold_), (control_ & FAST_BRIEF_CONTROL_NMS) != 0);
}

void FastBriefIp::on_video(const VideoBeat& beat) {
  if (beat.start_of_frame) start_frame(beat);
  if (!records_.frame()) return;
  decided_.clear();
  extractor_.push(static_cast<int>(beat.line), static_cast<int>(beat.first_pixel), beat.pixels,
                  static_cast<int>(beat.count), decided_);
  // A feature is decided at the pixel that completes its window, (x + 4, y + 4).
  for (const fast_brief::Feature& f : decided_) {
    fast_brief_record r{};
    r.x = static_cast<uint16_t>(f.x);
    r.y = static_cast<uint16_t>(f.y);
    r.score = static_cast<uint8_t>(f.score);
    r.kind = FAST_BRIEF_KIND_FEATURE;
    std::memcpy(r.u.descriptor, f.descriptor.data(), 16);
    records_.emit(
        records_.decision_time(static_cast<uint64_t>(f.x + fast_brief::StreamExtractor::kReach),
                               static_cast<uint64_t>(f.y + fast_brief::StreamExtractor::kReach)),
        r);
  }
  if (extractor_.frame_done()) {
    // The end record follows the frame's last decision, at (width, height).
    fast_brief_record r{};
    r.x = r.y = 0xFFFF;
    r.kind = FAST_BRIEF_KIND_END;
    records_.emit_end(records_.decision_time(static_cast<uint64_t>(extractor_.width()),
                                             static_cast<uint64_t>(extractor_.height())),
                      r);
  }
}

}  // namespace vp

namespace vp {

std::unique_ptr<Device> make_fast_brief(PlatformContext& platform,
                                        const config::ComponentConfig& c) {
  auto ip = std::make_unique<FastBriefIp>(
      "fast_brief", platform.services(), config_of<FastBriefConfig>(c), platform.scenario().camera);
  // Camera stream in; its record stream into the DMA's S2MM channel (validated: a DMA).
  platform.subscribe_to_camera(*ip);
  static_cast<AxiDma*>(platform.device("dma"))->take_s2mm_stream_from(ip->output);
  return ip;
}

}  // namespace vp
