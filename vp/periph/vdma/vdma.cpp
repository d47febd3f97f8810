#include "vdma.h"

#include <algorithm>

#include "regs.h"
#include "vp/config/units.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/report.h"
#include "vp/periph/component.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {VDMA_REGISTERS(SLAMVP_REGISTER)};
}  // namespace

Vdma::Vdma(sc_core::sc_module_name name, const Services& services, const VdmaConfig& config,
           unsigned bus_bytes, const Mm2sVideo* mm2s)
    : Device(name, services, kRegisters),
      master(services, basename(), bus_bytes, config.outstanding, config.max_burst_beats),
      config_(config),
      cr_(regs_.at(VDMA_S2MM_CR)),
      sr_(regs_.at(VDMA_S2MM_SR)),
      frmstore_(regs_.at(VDMA_S2MM_FRMSTORE)),
      vsize_(regs_.at(VDMA_S2MM_VSIZE)),
      hsize_(regs_.at(VDMA_S2MM_HSIZE)),
      stride_(regs_.at(VDMA_S2MM_FRMDLY_STRIDE)),
      vdma_column_(mm2s ? -1
                        : frames_.add_time_column("t_" + std::string(basename()) + "_ns", true)),
      dropped_lines_(stats_.counter(stat("dropped_lines"))),
      frames_counter_(stats_.counter(stat("frames"))),
      track_(track("frames")),
      mm2s_cr_(regs_.at(VDMA_MM2S_CR)),
      mm2s_sr_(regs_.at(VDMA_MM2S_SR)),
      mm2s_frmstore_(regs_.at(VDMA_MM2S_FRMSTORE)),
      mm2s_vsize_(regs_.at(VDMA_MM2S_VSIZE)),
      mm2s_hsize_(regs_.at(VDMA_MM2S_HSIZE)),
      mm2s_stride_(regs_.at(VDMA_MM2S_FRMDLY_STRIDE)) {
  add_interrupt_output(irq_mm2s);
  stats_.value(stat("stall_ns"), [this] { return static_cast<double>(stall_ps_) * 1e-3; });
  stats_.value(stat("max_line_buffer_bytes"), [this] { return max_fifo_; });
  stats_.value(stat("status"), [this] { return static_cast<uint64_t>(status()); });
  regs_.on_write(VDMA_S2MM_CR, [this](const RegisterEvent&) {
    if (cr_ & VDMA_CR_RESET) {
      reset();
      return;
    }
    if (!(cr_ & VDMA_CR_RS)) {
      started_ = false;  // halt: no new lines; writes in flight complete
      in_frame_ = false;
    }
    frames_to_irq_ = frames_per_interrupt();
  });
  regs_.compute(VDMA_S2MM_SR, [this](const RegisterEvent&) { return status(); });
  regs_.on_write(VDMA_S2MM_FRMSTORE, [this](const RegisterEvent&) {
    frmstore_ = std::clamp(frmstore_, 1u, VDMA_MAX_FRAMES);
  });
  regs_.on_write(VDMA_S2MM_VSIZE, [this](const RegisterEvent&) {
    if (cr_ & VDMA_CR_RS) started_ = true;
  });
  regs_.compute(VDMA_PARK_PTR, [this](const RegisterEvent& e) {
    return e.value | (buffer_ << VDMA_PARK_WR_STORE_SHIFT);
  });
  SC_HAS_PROCESS(Vdma);
  SC_THREAD(writer);
  SC_THREAD(completions);
  mm2s_control();
  SC_THREAD(mm2s_reader);
  if (!mm2s) return;
  video_ = *mm2s;
  video_clock_.emplace(std::string(this->name()) + ".video_clock", mm2s->pixel_clock);
  mm2s_frames_counter_ = &stats_.counter(stat("mm2s_frames"));
  stats_.value(stat("mm2s_min_lead_ns"), [this] {
    return mm2s_min_lead_ps_ == UINT64_MAX ? 0.0 : static_cast<double>(mm2s_min_lead_ps_) * 1e-3;
  });
  stats_.value(stat("mm2s_status"), [this] { return static_cast<uint64_t>(mm2s_status()); });
  mm2s_track_ = track("mm2s");
  SC_THREAD(mm2s_video);
}

std::optional<uint64_t> Vdma::buffer_of(uint64_t camera_frame) const {
  const auto it = buffer_of_frame_.find(camera_frame);
  if (it == buffer_of_frame_.end()) return std::nullopt;
  return it->second;
}

uint32_t Vdma::frames_per_interrupt() const {
  return std::max(1u, (cr_ >> VDMA_CR_IRQ_FRAME_COUNT_SHIFT) & 0xFFu);  // IRQFrameCount 0 acts as 1
}

uint32_t Vdma::status() const {
  const bool halted = !(cr_ & VDMA_CR_RS) && queue_.empty() && master.in_flight() == 0;
  return sr_ | (halted ? VDMA_SR_HALTED : 0u) | (frames_to_irq_ << VDMA_SR_IRQ_FRAME_COUNT_SHIFT);
}

uint32_t Vdma::start_address(uint32_t buffer) const {
  return regs_.get(VDMA_S2MM_START_ADDRESS(buffer));
}

uint32_t Vdma::park_ref() const {
  return (regs_.get(VDMA_PARK_PTR) >> VDMA_PARK_WR_REF_SHIFT) & 0x1Fu;
}

void Vdma::reset() {
  regs_.reset();
  mm2s_started_ = false;
  mm2s_first_frame_ = true;
  mm2s_frames_to_irq_ = 1;
  started_ = false;
  in_frame_ = false;
  first_frame_ = true;
  frames_to_irq_ = 1;
}

void Vdma::flag(uint32_t bits) {
  sr_ |= bits;
  if ((bits & VDMA_SR_ERROR_BITS) && (cr_ & VDMA_CR_ERR_IRQ_EN)) {
    sr_ |= VDMA_SR_ERR_IRQ;
    irq.raise();
  }
}

void Vdma::geometry_error(uint32_t bit, uint64_t frame, const std::string& what) {
  flag(bit);
  if (!config_.stop_on_geometry_error) return;
  report_error(kMsgRun, std::string(name()) + ": frame " + std::to_string(frame) + ": " + what +
                            " (VDMASR " + format_hex(sr_) +
                            "): the firmware programmed a frame size the camera does not send");
}

void Vdma::start_frame(uint64_t frame) {
  if (in_frame_) {
    if (line_ < vsize_) {  // the previous frame ended short
      geometry_error(VDMA_SR_SOF_EARLY, frame_,
                     "the camera's frame has " + std::to_string(stream_lines_) +
                         " lines, VSIZE is " + std::to_string(vsize_) + " (SOF early)");
    } else if (stream_lines_ > vsize_) {
      geometry_error(VDMA_SR_SOF_LATE, frame_,
                     "the camera's frame has " + std::to_string(stream_lines_) +
                         " lines, VSIZE is " + std::to_string(vsize_) + " (SOF late)");
    }
    close_frame(frame_);
  }
  stream_lines_ = 0;
  in_frame_ = started_;
  if (!in_frame_) return;
  // Circular: the next buffer in turn; park: the one WrFrmPtrRef names.
  if (cr_ & VDMA_CR_CIRCULAR)
    buffer_ = first_frame_ ? 0 : (buffer_ + 1) % frmstore_;
  else
    buffer_ = std::min(park_ref(), frmstore_ - 1);
  first_frame_ = false;
  frame_ = frame;
  line_ = 0;
  late_flagged_ = false;
  progress_[frame].buffer_address = start_address(buffer_);
  buffer_of_frame_[frame] = start_address(buffer_);
}

void Vdma::close_frame(uint64_t frame) {
  auto it = progress_.find(frame);
  if (it == progress_.end() || it->second.closed) return;
  it->second.closed = true;
  maybe_done(frame);
}

void Vdma::queue_burst(const VideoBeat& beat, uint32_t last_index) {
  if (assembling_.empty()) return;
  Burst b;
  b.ready = beat.pixel_clock->edge(beat.first_edge + last_index + 1);
  b.address = assembling_address_;
  b.data.swap(assembling_);
  // The next burst fills a buffer the writer has given back (no allocation per burst).
  if (!spare_buffers_.empty()) {
    assembling_.swap(spare_buffers_.back());
    spare_buffers_.pop_back();
    assembling_.clear();
  } else {
    assembling_.reserve(master.burst_bytes());
  }
  b.frame = frame_;
  ++progress_[frame_].queued;
  queue_.push_back(std::move(b));
  queued_.notify(sc_core::SC_ZERO_TIME);
}

void Vdma::on_video(const VideoBeat& beat) {
  if (beat.start_of_frame) start_frame(beat.frame);
  if (!in_frame_ || beat.frame != frame_) return;  // not running, or waiting for a frame start
  // The stream's bytes: a pixel is beat.bytes_per_pixel of them (HSIZE counts bytes).
  const uint32_t bpp = beat.bytes_per_pixel, bytes = beat.count * bpp;
  const uint32_t first = beat.first_pixel * bpp;  // x of the beat's first byte
  if (first == 0 && bytes > 0) {
    // A new line: too many for the frame, or no room in the line buffer?
    line_bytes_ = 0;
    line_dropped_ = line_ >= vsize_;
    if (line_dropped_ && !late_flagged_) {
      flag(VDMA_SR_SOF_LATE);
      late_flagged_ = true;
    } else if (!line_dropped_ && fifo_bytes_ + hsize_ > config_.line_buffer.bytes) {
      line_dropped_ = true;
      dropped_lines_.add();
      flag(VDMA_SR_INT_ERR);
      if (tracer_.on(TraceCategory::Memory)) {
        tracer_.instant(TraceCategory::Memory, track_, "line dropped", sc_core::sc_time_stamp(),
                        {{"frame", beat.frame}, {"line", static_cast<uint64_t>(beat.line)}});
      }
    }
  }
  // The beat's bytes in runs: each run fills the burst being assembled up to
  // its size, HSIZE or the beat's end (bytes past HSIZE, or of a dropped
  // line, are not stored). A burst is ready at its last byte's clock edge.
  for (uint32_t i = 0; i < bytes;) {
    const uint32_t x = first + i;
    if (line_dropped_ || x >= hsize_) {
      i = bytes;
      break;
    }
    if (assembling_.empty())
      assembling_address_ = uint64_t{start_address(buffer_)} + uint64_t{line_} * stride_ + x;
    const uint32_t room = static_cast<uint32_t>(master.burst_bytes() - assembling_.size());
    const uint32_t n = std::min({room, hsize_ - x, bytes - i});
    assembling_.insert(assembling_.end(), beat.pixels + i, beat.pixels + i + n);
    line_bytes_ += n;
    fifo_bytes_ += n;
    i += n;
    const bool last_of_line = beat.end_of_line && i == bytes;
    if (assembling_.size() == master.burst_bytes() || x + n == hsize_ || last_of_line)
      queue_burst(beat, (i - 1) / bpp);
  }
  if (beat.end_of_line && bytes > 0) {
    const uint32_t end = first + bytes;  // the line's length in bytes
    ++stream_lines_;
    if (!line_dropped_ && end != hsize_) {
      geometry_error(
          end < hsize_ ? VDMA_SR_EOL_EARLY : VDMA_SR_EOL_LATE, frame_,
          "line " + std::to_string(beat.line) + " has " + std::to_string(end / bpp) + " pixels" +
              (bpp > 1 ? " (" + std::to_string(end) + " bytes)" : std::string()) + ", HSIZE is " +
              std::to_string(hsize_) + " bytes (EOL " + (end < hsize_ ? "early" : "late") + ")");
    }
    if (line_ < vsize_ && ++line_ == vsize_) close_frame(frame_);
  }
}

void Vdma::writer() {
  while (true) {
    while (queue_.empty()) wait(queued_);
    if (queue_.front().ready > sc_core::sc_time_stamp())
      wait(queue_.front().ready - sc_core::sc_time_stamp());
    // The backlog: bytes clocked in and waiting for the bus (the same in line and pixel mode).
    uint64_t backlog = 0;
    for (const Burst& q : queue_) {
      if (q.ready > sc_core::sc_time_stamp()) break;
      backlog += q.data.size();
    }
    max_fifo_ = std::max(max_fifo_, backlog);
    Burst b = std::move(queue_.front());
    queue_.pop_front();
    FrameProgress& p = progress_[b.frame];
    if (!p.issued) p.first_issue = b.ready;
    p.issued = true;
    if (s2mm_busy_wave_) s2mm_busy_wave_->set(1);  // a frame's bursts on the bus
    const uint64_t frame = b.frame;
    const auto bytes = static_cast<unsigned>(b.data.size());
    master.write(b.address, b.data.data(), bytes,
                 [this, frame](const tlm::tlm_generic_payload& gp, const sc_core::sc_time& at) {
                   FrameProgress& f = progress_[frame];
                   ++f.completed;
                   f.last_response = std::max(f.last_response, at);
                   if (gp.get_response_status() == tlm::TLM_ADDRESS_ERROR_RESPONSE)
                     flag(VDMA_SR_DEC_ERR);
                   else if (gp.is_response_error())
                     flag(VDMA_SR_SLV_ERR);
                   maybe_done(frame);
                 });
    // Accepted by the interconnect: its bytes have left the line buffer (the
    // master copied them), and the buffer can hold another burst.
    fifo_bytes_ -= bytes;
    if (spare_buffers_.size() < kSpareBuffers) spare_buffers_.push_back(std::move(b.data));
    stall_ps_ += to_ps(sc_core::sc_time_stamp() - b.ready);
  }
}

void Vdma::maybe_done(uint64_t frame) {
  FrameProgress& p = progress_[frame];
  if (!p.closed || p.completed != p.queued) return;
  const sc_core::sc_time at = std::max(p.last_response, sc_core::sc_time_stamp());
  finishing_.emplace(at, frame);
  finishing_event_.notify(at - sc_core::sc_time_stamp());
}

void Vdma::completions() {
  while (true) {
    wait(finishing_event_);
    while (!finishing_.empty() && finishing_.begin()->first <= sc_core::sc_time_stamp()) {
      const auto [at, frame] = *finishing_.begin();
      finishing_.erase(finishing_.begin());
      const FrameProgress p = progress_[frame];
      progress_.erase(frame);
      if (s2mm_busy_wave_ && std::none_of(progress_.begin(), progress_.end(),
                                          [](const auto& f) { return f.second.issued; }))
        s2mm_busy_wave_->set(at, 0);
      ++frames_written_;
      frames_counter_.add();
      frames_.set_time(frame, vdma_column_, at);
      tracer_.complete(TraceCategory::Memory, track_, "frame " + std::to_string(frame),
                       std::min(p.first_issue, at), at,
                       {{"frame", frame}, {"buffer", format_hex(p.buffer_address)}});
      if (--frames_to_irq_ == 0) {
        frames_to_irq_ = frames_per_interrupt();
        sr_ |= VDMA_SR_FRMCNT_IRQ;
        if (cr_ & VDMA_CR_FRMCNT_IRQ_EN) irq.raise();
      }
    }
    if (!finishing_.empty())
      finishing_event_.notify(finishing_.begin()->first - sc_core::sc_time_stamp());
  }
}

}  // namespace vp

namespace vp {

std::unique_ptr<Device> make_vdma(PlatformContext& platform, const config::ComponentConfig& c) {
  const VdmaConfig& config = config_of<VdmaConfig>(c);
  // With camera.delivery: memory the read channel streams the stored frames
  // and the write channel has no input; else the camera's stream comes in.
  const Mm2sVideo* video = platform.memory_video();
  auto vdma = std::make_unique<Vdma>("vdma", platform.services(), config,
                                     platform.port_bytes(config.port), video);
  if (!video) platform.subscribe_to_camera(*vdma);
  platform.attach_master(vdma->master.socket, config.port, "vdma");
  return vdma;
}

std::unique_ptr<Device> make_depth_vdma(PlatformContext& platform,
                                        const config::ComponentConfig& c) {
  const DepthVdmaConfig& config = config_of<DepthVdmaConfig>(c);
  auto vdma = std::make_unique<Vdma>("depth_vdma", platform.services(), config,
                                     platform.port_bytes(config.port));
  platform.subscribe_to_camera_depth(*vdma);
  platform.attach_master(vdma->master.socket, config.port, "depth_vdma");
  return vdma;
}

}  // namespace vp
