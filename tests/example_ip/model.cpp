#include "model.h"

#include <algorithm>

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {LINE_STATS_REGISTERS(SLAMVP_REGISTER)};
}  // namespace

LineStatsIp::LineStatsIp(sc_core::sc_module_name name, const Services& services,
                         const LineStatsConfig& config, const CameraConfig& camera,
                         unsigned bus_bytes)
    : Device(name, services, kRegisters),
      master(services, basename(), bus_bytes, config.outstanding, 2),
      config_(config),
      height_(camera.height),
      control_(regs_.at(LINE_STATS_CONTROL)),
      base_(regs_.at(LINE_STATS_BASE)),
      records_(regs_.at(LINE_STATS_RECORDS)),
      irq_status_(regs_.at(LINE_STATS_IRQ_STATUS)),
      time_column_(frames_.add_time_column("t_line_stats_ns", true)),
      records_counter_(stats_.counter(stat("records"))),
      frames_counter_(stats_.counter(stat("frames"))) {
  regs_.set_reset_value(LINE_STATS_BASE, static_cast<uint32_t>(config.base));
  SC_HAS_PROCESS(LineStatsIp);
  SC_THREAD(writer);
}

void LineStatsIp::on_video(const VideoBeat& beat) {
  if (beat.start_of_frame) {
    frame_on_ = (control_ & LINE_STATS_CONTROL_ENABLE) != 0;
    frame_base_ = base_ + (beat.frame % config_.ring) * height_ * sizeof(line_stats_record);
  }
  if (!frame_on_) return;
  if (beat.first_pixel == 0) {
    line_ = {};
    line_.frame = static_cast<uint32_t>(beat.frame);
    line_.line = static_cast<uint16_t>(beat.line);
    line_.min = 255;
  }
  for (uint32_t i = 0; i < beat.count; ++i) {
    const uint8_t v = beat.pixels[i];
    line_.min = std::min(line_.min, v);
    line_.max = std::max(line_.max, v);
    line_.sum += v;
  }
  line_.pixels += beat.count;
  if (!beat.end_of_line) return;
  const uint64_t last_pixel = beat.first_edge + beat.count - 1;
  pending_.push_back({beat.pixel_clock->edge(last_pixel + config_.pipeline_latency),
                      frame_base_ + beat.line * sizeof(line_stats_record), line_});
  pending_event_.notify(sc_core::SC_ZERO_TIME);
}

void LineStatsIp::writer() {
  while (true) {
    while (pending_.empty()) wait(pending_event_);
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    if (pending_.front().at > now) {
      wait(pending_.front().at - now);
      continue;
    }
    const Pending p = pending_.front();
    pending_.pop_front();
    master.write(p.address, reinterpret_cast<const uint8_t*>(&p.record), sizeof p.record,
                 [this, r = p.record](const tlm::tlm_generic_payload&, const sc_core::sc_time& at) {
                   answered(r, at);
                 });
  }
}

void LineStatsIp::answered(const line_stats_record& r, const sc_core::sc_time& at) {
  ++records_;
  records_counter_.add();
  if (r.line + 1u != height_) return;
  frames_.set_time(r.frame, time_column_, at);
  frames_counter_.add();
  irq_status_ |= LINE_STATS_IRQ_FRAME;
  if (control_ & LINE_STATS_CONTROL_IRQ_FRAME) irq.raise();
}

std::unique_ptr<Device> make_line_stats(PlatformContext& platform,
                                        const config::ComponentConfig& c) {
  const LineStatsConfig& config = config_of<LineStatsConfig>(c);
  auto ip =
      std::make_unique<LineStatsIp>("line_stats", platform.services(), config,
                                    platform.scenario().camera, platform.port_bytes(config.port));
  platform.subscribe_to_camera(*ip);
  platform.attach_master(ip->master.socket, config.port, "line_stats");
  return ip;
}

}  // namespace vp

SLAMVP_REGISTER_COMPONENT(line_stats);
