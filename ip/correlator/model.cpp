#include "model.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace vp {

namespace {
int16_t low(uint32_t v) {
  return static_cast<int16_t>(v & 0xFFFFu);
}
int16_t high(uint32_t v) {
  return static_cast<int16_t>(v >> 16);
}
}  // namespace

CorrelatorIp::CorrelatorIp(sc_core::sc_module_name name, const CorrelatorConfig& config,
                           const CameraConfig& camera, StatsRegistry& stats, Tracer& tracer)
    : sc_module(name),
      socket("socket"),
      config_(config),
      variant_(correlator::popcount_variant(config.popcount)),
      h_total_(camera.h_total),
      width_(static_cast<int>(camera.width)),
      height_(static_cast<int>(camera.height)),
      engine_(static_cast<int>(camera.width), static_cast<int>(camera.height)),
      engine_index_(CORR_MAX_SLOTS, -1),
      core_(CORR_MAX_SLOTS, CORR_NO_CORE),
      ready_(CORR_MAX_SLOTS),
      frames_(stats.counter("correlator.frames")),
      active_per_frame_(stats.histogram("correlator.active_per_frame")),
      window_pixels_(stats.histogram("correlator.window_pixels")),
      result_time_(stats.histogram("correlator.result_time_ms", 1e-9)),
      tracer_(tracer),
      track_(tracer.track("correlator", "frames")) {
  if (!variant_) throw std::invalid_argument("correlator: unknown popcount " + config.popcount);
  socket.register_b_transport(this, &CorrelatorIp::b_transport);
  // The synthesis figures behind the timing, and what each variant sustains
  // with this camera's timing (one pixel per clock).
  const double frame_clocks = static_cast<double>(camera.h_total * camera.v_total);
  stats.value("ips.correlator", [this, frame_clocks] {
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
    if ((slots_[s].control & CORR_SLOT_ENABLE) && !windows[s].empty()) wanted.push_back(s);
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
    const SlotRegisters& r = slots_[s];
    slots[s].window = {low(r.top_left), high(r.top_left), low(r.bottom_right),
                       high(r.bottom_right)};
    std::memcpy(slots[s].descriptor.data(), r.descriptor.data(), 16);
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
  frame_id_ = static_cast<uint32_t>(beat.frame);
  frames_.add();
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
  irq_status_ |= CORR_IRQ_DONE;
  result_time_.add(to_ps(last_ready_ - frame_start_));
  tracer_.complete(TraceCategory::Ip, track_, "frame " + std::to_string(frame_id_), frame_start_,
                   last_ready_, {{"slots", static_cast<uint64_t>(active_)}});
  if ((control_ & CORR_CONTROL_IRQ_DONE) && on_interrupt) on_interrupt();
}

uint32_t CorrelatorIp::read_slot(unsigned s, uint32_t reg, const sc_core::sc_time& at) const {
  const SlotRegisters& r = slots_[s];
  if (reg < CORR_SLOT_TOP_LEFT) return r.descriptor[reg / 4];
  switch (reg) {
    case CORR_SLOT_TOP_LEFT:
      return r.top_left;
    case CORR_SLOT_BOTTOM_RIGHT:
      return r.bottom_right;
    case CORR_SLOT_CONTROL:
      return r.control;
    case CORR_SLOT_CORE:
      return core_[s];
    default:
      break;
  }
  // Results: from the time the window's last pixel has gone through the pipeline.
  const int i = engine_index_[s];
  if (i < 0 || at < ready_[s]) return 0;
  const correlator::Result& res = engine_.results()[static_cast<size_t>(i)];
  if (!res.valid) return 0;
  if (reg == CORR_SLOT_RESULT) return static_cast<uint32_t>(res.distance) | CORR_RESULT_VALID;
  return static_cast<uint32_t>(res.x) | (static_cast<uint32_t>(res.y) << 16);
}

void CorrelatorIp::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  const uint64_t offset = gp.get_address();
  if (gp.get_data_length() != 4 || offset % 4 != 0) {
    gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  uint32_t v = 0;
  std::memcpy(&v, gp.get_data_ptr(), 4);
  const bool slot = offset >= CORR_SLOT(0) && offset < CORR_SLOT(CORR_MAX_SLOTS);
  const auto s = static_cast<unsigned>((offset - CORR_SLOT(0)) / 0x40);
  const auto reg = static_cast<uint32_t>(offset % 0x40);
  const bool result_reg =
      reg == CORR_SLOT_RESULT || reg == CORR_SLOT_RESULT_XY || reg == CORR_SLOT_CORE;
  if (slot && (reg > CORR_SLOT_CORE || (reg > CORR_SLOT_CONTROL && !result_reg))) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (gp.is_write()) {
    if (slot) {
      if (result_reg) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);  // read only
        return;
      }
      SlotRegisters& r = slots_[s];
      if (reg < CORR_SLOT_TOP_LEFT)
        r.descriptor[reg / 4] = v;
      else if (reg == CORR_SLOT_TOP_LEFT)
        r.top_left = v;
      else if (reg == CORR_SLOT_BOTTOM_RIGHT)
        r.bottom_right = v;
      else
        r.control = v & CORR_SLOT_ENABLE;
    } else if (offset == CORR_CONTROL) {
      control_ = v & CORR_CONTROL_IRQ_DONE;
      if (v & CORR_CONTROL_ARM) armed_ = true;
    } else if (offset == CORR_IRQ_STATUS) {
      irq_status_ &= ~v;
    } else {
      gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return;
    }
  } else {
    if (slot) {
      v = read_slot(s, reg, sc_core::sc_time_stamp() + delay);
    } else {
      switch (offset) {
        case CORR_ID:
          v = CORR_ID_VALUE;
          break;
        case CORR_CONTROL:
          v = control_ | (armed_ ? CORR_CONTROL_ARM : 0u);
          break;
        case CORR_STATUS:
          v = (armed_ ? CORR_STATUS_ARMED : 0u) | (busy_ ? CORR_STATUS_BUSY : 0u) |
              (done_ ? CORR_STATUS_DONE : 0u) | (unscheduled_ ? CORR_STATUS_UNSCHEDULED : 0u);
          break;
        case CORR_CORES:
          v = static_cast<uint32_t>(config_.n);
          break;
        case CORR_FRAME_ID:
          v = frame_id_;
          break;
        case CORR_IRQ_STATUS:
          v = irq_status_;
          break;
        case CORR_ACTIVE:
          v = active_;
          break;
        default:
          gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
          return;
      }
    }
    std::memcpy(gp.get_data_ptr(), &v, 4);
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace vp
