#include "model.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "vp/kernel/report.h"
#include "vp/periph/component.h"

namespace vp {

namespace {
int16_t low(uint32_t v) {
  return static_cast<int16_t>(v & 0xFFFFu);
}
int16_t high(uint32_t v) {
  return static_cast<int16_t>(v >> 16);
}
constexpr RegisterInfo kRegisters[] = {CORR_REGISTERS(SLAMVP_REGISTER)};
}  // namespace

CorrelatorIp::CorrelatorIp(sc_core::sc_module_name name, const Services& services,
                           const CorrelatorConfig& config, const CameraConfig& camera)
    : Device(name, services, kRegisters),
      config_(config),
      variant_(correlator::popcount_variant(config.popcount)),
      h_total_(camera.h_total),
      width_(static_cast<int>(camera.width)),
      height_(static_cast<int>(camera.height)),
      engine_(static_cast<int>(camera.width), static_cast<int>(camera.height)),
      control_(regs_.at(CORR_CONTROL)),
      irq_status_(regs_.at(CORR_IRQ_STATUS)),
      frame_id_(regs_.at(CORR_FRAME_ID)),
      active_(regs_.at(CORR_ACTIVE)),
      engine_index_(CORR_MAX_SLOTS, -1),
      core_(CORR_MAX_SLOTS, CORR_NO_CORE),
      ready_(CORR_MAX_SLOTS),
      frames_counter_(stats_.counter(stat("frames"))),
      active_per_frame_(stats_.histogram(stat("active_per_frame"))),
      window_pixels_(stats_.histogram(stat("window_pixels"))),
      result_time_(stats_.histogram(stat("result_time_ms"), 1e-9)),
      track_(track("frames")) {
  if (!variant_) throw std::invalid_argument("correlator: unknown popcount " + config.popcount);
  regs_.set_reset_value(CORR_CORES, static_cast<uint32_t>(config.n));
  regs_.on_write(CORR_CONTROL, [this](const RegisterEvent& e) {
    if (e.data & CORR_CONTROL_ARM) armed_ = true;
  });
  regs_.compute(CORR_CONTROL, [this](const RegisterEvent& e) {
    return e.value | (armed_ ? CORR_CONTROL_ARM : 0u);
  });
  regs_.compute(CORR_STATUS, [this](const RegisterEvent&) {
    return (armed_ ? CORR_STATUS_ARMED : 0u) | (busy_ ? CORR_STATUS_BUSY : 0u) |
           (done_ ? CORR_STATUS_DONE : 0u) | (unscheduled_ ? CORR_STATUS_UNSCHEDULED : 0u);
  });
  regs_.compute(CORR_SLOT(0) + CORR_SLOT_CORE,
                [this](const RegisterEvent& e) { return core_[e.index]; });
  for (const uint32_t reg : {CORR_SLOT_RESULT, CORR_SLOT_RESULT_XY})
    regs_.compute(CORR_SLOT(0) + reg,
                  [this, reg](const RegisterEvent& e) { return result(e.index, reg, e.time); });
  // The synthesis figures behind the timing, and what each variant sustains
  // with this camera's timing (one pixel per clock).
  const double frame_clocks = static_cast<double>(camera.h_total * camera.v_total);
  stats_.value("ips." + std::string(basename()), [this, frame_clocks] {
    nlohmann::json j;
    j["popcount"] = config_.popcount;
    j["cores"] = config_.n;
    j["pipeline_clocks"] = latency_clocks();
    for (const correlator::PopcountVariant& v : correlator::kPopcountVariants)
      j["variants"][v.name] = {{"stages", v.stages},
                               {"max_pclk_MHz", v.fmax_hz / 1e6},
                               {"max_fps", v.fmax_hz / frame_clocks}};
    return j;
  });
  SC_HAS_PROCESS(CorrelatorIp);
  SC_METHOD(done);
  sensitive << done_event_;
  dont_initialize();
}

void CorrelatorIp::assign_cores(const std::vector<correlator::Window>& windows) {
  std::fill(core_.begin(), core_.end(), CORR_NO_CORE);
  unscheduled_ = false;
  std::vector<unsigned> wanted;
  for (unsigned s = 0; s < CORR_MAX_SLOTS; ++s)
    if ((slot_register(s, CORR_SLOT_CONTROL) & CORR_SLOT_ENABLE) && !windows[s].empty())
      wanted.push_back(s);
  const auto cores = static_cast<unsigned>(config_.n);
  if (!config_.scheduler) {
    // A core per slot, in slot order.
    for (size_t i = 0; i < wanted.size(); ++i) {
      if (i < cores)
        core_[wanted[i]] = static_cast<uint32_t>(i);
      else
        unscheduled_ = true;
    }
    return;
  }
  // The scheduler: windows by first row; each goes to the first core whose
  // last window ended on an earlier row (a core searches one window at a time).
  std::stable_sort(wanted.begin(), wanted.end(),
                   [&](unsigned a, unsigned b) { return windows[a].y0 < windows[b].y0; });
  std::vector<int> last_row(cores, -1);
  for (unsigned s : wanted) {
    bool placed = false;
    for (unsigned c = 0; c < cores && !placed; ++c) {
      if (last_row[c] < windows[s].y0) {
        core_[s] = c;
        last_row[c] = windows[s].y1;
        placed = true;
      }
    }
    unscheduled_ = unscheduled_ || !placed;
  }
}

void CorrelatorIp::start_frame(const VideoBeat& beat) {
  if (!armed_) return;  // the results of the last frame stay readable
  armed_ = false;
  std::vector<correlator::Slot> slots(CORR_MAX_SLOTS);
  std::vector<correlator::Window> windows(CORR_MAX_SLOTS);
  for (unsigned s = 0; s < CORR_MAX_SLOTS; ++s) {
    const uint32_t top_left = slot_register(s, CORR_SLOT_TOP_LEFT);
    const uint32_t bottom_right = slot_register(s, CORR_SLOT_BOTTOM_RIGHT);
    slots[s].window = {low(top_left), high(top_left), low(bottom_right), high(bottom_right)};
    for (unsigned k = 0; k < 4; ++k) {
      const uint32_t word = slot_register(s, CORR_SLOT_DESCRIPTOR(k));
      std::memcpy(slots[s].descriptor.data() + 4 * k, &word, 4);
    }
    windows[s] = correlator::clip(slots[s].window, width_, height_);
  }
  assign_cores(windows);
  frame_start_ = beat.pixel_time(0);
  last_ready_ = frame_start_;
  active_ = 0;
  uint64_t pixels = 0;
  for (unsigned s = 0; s < CORR_MAX_SLOTS; ++s) {
    slots[s].enabled = core_[s] != CORR_NO_CORE;
    engine_index_[s] = slots[s].enabled ? static_cast<int>(s) : -1;
    if (!slots[s].enabled) continue;
    ++active_;
    const correlator::Window& w = windows[s];
    pixels += static_cast<uint64_t>(w.x1 - w.x0 + 1) * static_cast<uint64_t>(w.y1 - w.y0 + 1);
    // The window's last pixel's decision position, then the pipeline.
    const uint64_t edge = beat.first_edge + static_cast<uint64_t>(w.y1 + 4) * h_total_ +
                          static_cast<uint64_t>(w.x1 + 4) + latency_clocks();
    ready_[s] = beat.pixel_clock->edge(edge);
    last_ready_ = std::max(last_ready_, ready_[s]);
  }
  engine_.start_frame(slots);
  in_frame_ = true;
  busy_ = true;
  done_ = false;
  if (busy_wave_) busy_wave_->set(1);
  if (done_wave_) done_wave_->set(0);
  frame_id_ = static_cast<uint32_t>(beat.frame);
  frames_counter_.add();
  active_per_frame_.add(active_);
  window_pixels_.add(pixels);
  done_event_.cancel();
  done_event_.notify(last_ready_ - sc_core::sc_time_stamp());
}

void CorrelatorIp::on_video(const VideoBeat& beat) {
  if (beat.start_of_frame) start_frame(beat);
  if (!in_frame_) return;
  engine_.push(static_cast<int>(beat.line), static_cast<int>(beat.first_pixel), beat.pixels,
               static_cast<int>(beat.count));
  if (engine_.frame_done()) in_frame_ = false;
}

void CorrelatorIp::done() {
  busy_ = false;
  done_ = true;
  if (busy_wave_) busy_wave_->set(0);
  if (done_wave_) done_wave_->set(1);
  irq_status_ |= CORR_IRQ_DONE;
  result_time_.add(to_ps(last_ready_ - frame_start_));
  tracer_.complete(TraceCategory::Ip, track_, "frame " + std::to_string(frame_id_), frame_start_,
                   last_ready_, {{"slots", static_cast<uint64_t>(active_)}});
  if (control_ & CORR_CONTROL_IRQ_DONE) irq.raise();
}

uint32_t CorrelatorIp::result(unsigned s, uint32_t reg, const sc_core::sc_time& at) const {
  // Results: from the time the window's last pixel has gone through the pipeline.
  const int i = engine_index_[s];
  if (i < 0 || at < ready_[s]) return 0;
  const correlator::Result& res = engine_.results()[static_cast<size_t>(i)];
  if (!res.valid) return 0;
  if (reg == CORR_SLOT_RESULT) return static_cast<uint32_t>(res.distance) | CORR_RESULT_VALID;
  return static_cast<uint32_t>(res.x) | (static_cast<uint32_t>(res.y) << 16);
}

}  // namespace vp

namespace vp {

std::unique_ptr<Device> make_correlator(PlatformContext& platform,
                                        const config::ComponentConfig& c) {
  const CorrelatorConfig& config = config_of<CorrelatorConfig>(c);
  const CameraConfig& camera = platform.scenario().camera;
  auto ip = std::make_unique<CorrelatorIp>("correlator", platform.services(), config, camera);
  platform.subscribe_to_camera(*ip);
  const auto* v = correlator::popcount_variant(config.popcount);
  if (static_cast<double>(camera.pclk_hz.hz) > v->fmax_hz)  // allowed by allow_overclock
    report_warning(kMsgRun, "the pixel clock " + format_frequency(camera.pclk_hz) +
                                " is above the correlator's fmax " +
                                format_frequency(Frequency{static_cast<uint64_t>(v->fmax_hz)}) +
                                " (popcount " + v->name + "): the hardware would not meet timing");
  return ip;
}

}  // namespace vp
