#include "model.h"

#include <cstring>

#include "vp/periph/axi_dma/axi_dma.h"
#include "vp/periph/component.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {FAST_BRIEF_REGISTERS(SLAMVP_REGISTER)};
}  // namespace

FastBriefIp::FastBriefIp(sc_core::sc_module_name name, const Services& services,
                         const FastBriefConfig& config, const CameraConfig& camera)
    : Device(name, services, kRegisters),
      output(config.fifo.bytes),
      config_(config),
      h_total_(camera.h_total),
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
      time_column_(frames_.add_time_column("t_features_ns", true)),
      count_column_(frames_.add_count_column("features")),
      frames_counter_(stats_.counter(stat("frames"))),
      features_(stats_.counter(stat("features"))),
      dropped_(stats_.counter(stat("dropped"))),
      lost_(stats_.counter(stat("lost"))),
      skipped_frames_(stats_.counter(stat("skipped_frames"))),
      features_per_frame_(stats_.histogram(stat("features_per_frame"))),
      list_latency_(stats_.histogram(stat("features_in_memory_ms"), 1e-9)),
      track_(track("frames")) {
  // The scenario's ips.fast_brief sets what the registers hold after reset.
  regs_.set_reset_value(FAST_BRIEF_CONTROL, config.nms ? FAST_BRIEF_CONTROL_NMS : 0u);
  regs_.set_reset_value(FAST_BRIEF_THRESHOLD, static_cast<uint32_t>(config.threshold));
  regs_.set_reset_value(FAST_BRIEF_MAX_FEATURES, static_cast<uint32_t>(config.max_features));
  regs_.compute(FAST_BRIEF_STATUS, [this](const RegisterEvent&) {
    return status_flags_ | (frames_busy_ ? FAST_BRIEF_STATUS_BUSY : 0u) |
           (skipped_ ? FAST_BRIEF_STATUS_SKIPPED : 0u);
  });
  output.producer_paced = false;  // records go in whole; the DMA takes them at its beat rate
  output.on_delivered = [this](uint64_t position, const sc_core::sc_time& at) {
    delivered(position, at);
  };
  stats_.value(stat("stream_bytes"), [this] { return stream_bytes_; });
  stats_.value(stat("max_fifo_bytes"), [this] { return max_fifo_bytes_; });
  SC_HAS_PROCESS(FastBriefIp);
  SC_THREAD(emitter);
}

void FastBriefIp::raise(uint32_t irq_bits) {
  irq_status_ |= irq_bits;
  const bool enabled =
      ((irq_bits & FAST_BRIEF_IRQ_FRAME) && (control_ & FAST_BRIEF_CONTROL_IRQ_FRAME)) ||
      ((irq_bits & FAST_BRIEF_IRQ_OVERFLOW) && (control_ & FAST_BRIEF_CONTROL_IRQ_OVERFLOW));
  if (enabled) irq.raise();
}

void FastBriefIp::start_frame(const VideoBeat& beat) {
  // ENABLE, NMS, THRESHOLD and MAX_FEATURES are taken at the start of frame.
  if (in_frame_) --frames_busy_;  // a frame cut short by the next one is abandoned
  in_frame_.reset();
  if (!(control_ & FAST_BRIEF_CONTROL_ENABLE)) return;
  // A frame needs room for a feature and its end record (and for the end
  // records still on their way in); with less, the output has not been
  // drained and the frame is skipped, so that every list that starts ends.
  size_t ends_pending = 0;
  for (const Pending& p : pending_) ends_pending += p.record.kind == FAST_BRIEF_KIND_END;
  skipped_ = output.space() < (2 + ends_pending) * FAST_BRIEF_RECORD_BYTES;
  if (skipped_) {
    skipped_frames_.add();
    return;
  }
  in_frame_ = std::make_shared<Frame>();
  in_frame_->number = beat.frame;
  in_frame_->start = beat.pixel_time(0);
  in_frame_->max_features = max_features_;
  pixel_clock_ = beat.pixel_clock;
  frame_edge_ = beat.first_edge;
  extractor_.start_frame(static_cast<int>(threshold_), (control_ & FAST_BRIEF_CONTROL_NMS) != 0);
  ++frames_busy_;
  if (busy_wave_) busy_wave_->set(1);
}

sc_core::sc_time FastBriefIp::decision_time(uint64_t x, uint64_t y) const {
  // The pixel-clock edge of raster position (x, y) of the frame (blanking
  // included), then the pipeline.
  return pixel_clock_->edge(frame_edge_ + y * h_total_ + x + config_.pipeline_latency);
}

void FastBriefIp::on_video(const VideoBeat& beat) {
  if (beat.start_of_frame) start_frame(beat);
  if (!in_frame_) return;
  decided_.clear();
  extractor_.push(static_cast<int>(beat.line), static_cast<int>(beat.first_pixel), beat.pixels,
                  static_cast<int>(beat.count), decided_);
  for (const fast_brief::Feature& f : decided_) {
    Pending p{};
    p.at = decision_time(static_cast<uint64_t>(f.x + fast_brief::StreamExtractor::kReach),
                         static_cast<uint64_t>(f.y + fast_brief::StreamExtractor::kReach));
    p.record.x = static_cast<uint16_t>(f.x);
    p.record.y = static_cast<uint16_t>(f.y);
    p.record.score = static_cast<uint8_t>(f.score);
    p.record.kind = FAST_BRIEF_KIND_FEATURE;
    std::memcpy(p.record.u.descriptor, f.descriptor.data(), 16);
    p.frame = in_frame_;
    pending_.push_back(p);
  }
  if (extractor_.frame_done()) {
    // The end record follows the frame's last decision, at (width, height).
    Pending p{};
    p.at = decision_time(static_cast<uint64_t>(extractor_.width()),
                         static_cast<uint64_t>(extractor_.height()));
    p.record.x = p.record.y = 0xFFFF;
    p.record.kind = FAST_BRIEF_KIND_END;
    p.frame = in_frame_;
    pending_.push_back(p);
    in_frame_.reset();
  }
  if (!pending_.empty()) pending_event_.notify(sc_core::SC_ZERO_TIME);
}

void FastBriefIp::emitter() {
  // Records enter the FIFO at their times, in order (times never decrease).
  while (true) {
    while (pending_.empty()) wait(pending_event_);
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    if (pending_.front().at > now) {
      wait(pending_.front().at - now);
      continue;
    }
    const Pending p = pending_.front();
    pending_.pop_front();
    enter(p);
  }
}

void FastBriefIp::enter(const Pending& p) {
  Frame& f = *p.frame;
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  fast_brief_record r = p.record;
  if (r.kind == FAST_BRIEF_KIND_FEATURE) {
    if (f.sent >= f.max_features) {
      // Beyond MAX_FEATURES: dropped; the first ones in raster order are kept.
      if (f.dropped++ == 0) raise(FAST_BRIEF_IRQ_OVERFLOW);
      dropped_.add();
      return;
    }
    if (output.space() < 2 * FAST_BRIEF_RECORD_BYTES) {
      // The FIFO keeps room for the end record; a feature that does not fit is lost.
      if (f.lost++ == 0 && f.dropped == 0) raise(FAST_BRIEF_IRQ_OVERFLOW);
      lost_.add();
      return;
    }
    ++f.sent;
    features_.add();
  } else {
    r.flags = static_cast<uint16_t>((f.dropped ? FAST_BRIEF_END_OVERFLOW : 0u) |
                                    (f.lost ? FAST_BRIEF_END_LOST : 0u));
    r.u.end.frame = static_cast<uint32_t>(f.number);
    r.u.end.features = f.sent;
    r.u.end.dropped = f.dropped;
    r.u.end.lost = f.lost;
  }
  const bool end = r.kind == FAST_BRIEF_KIND_END;
  output.push(reinterpret_cast<const uint8_t*>(&r), FAST_BRIEF_RECORD_BYTES, end);
  in_flight_.push_back({output.pushed_total(), r, now, p.frame});
  max_fifo_bytes_ = std::max<uint64_t>(max_fifo_bytes_, output.size());
  if (end) {
    last_features_ = f.sent;
    last_dropped_ = f.dropped;
    last_lost_ = f.lost;
    last_frame_ = static_cast<uint32_t>(f.number);
    status_flags_ =
        (f.dropped ? FAST_BRIEF_STATUS_OVERFLOW : 0u) | (f.lost ? FAST_BRIEF_STATUS_LOST : 0u);
    ++frames_done_;
    --frames_busy_;
    if (busy_wave_) busy_wave_->set(frames_busy_ > 0);
    frames_counter_.add();
    features_per_frame_.add(f.sent);
    raise(FAST_BRIEF_IRQ_FRAME);
  }
}

void FastBriefIp::delivered(uint64_t position, const sc_core::sc_time& at) {
  while (!in_flight_.empty() && in_flight_.front().stream_end <= position) {
    const InFlight r = in_flight_.front();
    in_flight_.pop_front();
    stream_bytes_ += FAST_BRIEF_RECORD_BYTES;
    if (on_record_in_memory) on_record_in_memory({r.frame->number, r.record, r.entered, at});
    Frame& f = *r.frame;
    if (r.record.kind == FAST_BRIEF_KIND_FEATURE) {
      f.last_feature_in_memory = at;
      continue;
    }
    // The frame's list is complete in memory: its last feature (or, with
    // none, the end record) is the frame's t_features_ns.
    const sc_core::sc_time t = f.sent ? f.last_feature_in_memory : at;
    frames_.set_count(f.number, count_column_, f.sent);
    frames_.set_time(f.number, time_column_, t);
    list_latency_.add(to_ps(t - f.start));
    tracer_.complete(TraceCategory::Ip, track_, "frame " + std::to_string(f.number), f.start, at,
                     {{"features", static_cast<uint64_t>(f.sent)},
                      {"dropped", static_cast<uint64_t>(f.dropped)},
                      {"lost", static_cast<uint64_t>(f.lost)}});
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
