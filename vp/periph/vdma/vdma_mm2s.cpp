// The VDMA's read channel (MM2S): frame buffers in DDR out as a video stream
// at the PL pixel clock (the timing rules: README.md, "The read channel").
#include <algorithm>

#include "regs.h"
#include "vdma.h"
#include "vp/config/units.h"
#include "vp/kernel/report.h"

namespace vp {

uint32_t Vdma::mm2s_status() const {
  const bool halted = !(mm2s_cr_ & VDMA_CR_RS) && !mm2s_started_ && mm2s_sending_ == 0;
  return mm2s_sr_ | (halted ? VDMA_SR_HALTED : 0u) |
         (mm2s_frames_to_irq_ << VDMA_SR_IRQ_FRAME_COUNT_SHIFT);
}

void Vdma::mm2s_control() {
  regs_.on_write(VDMA_MM2S_CR, [this](const RegisterEvent&) {
    if (mm2s_cr_ & VDMA_CR_RESET) {
      reset();
      return;
    }
    if (!(mm2s_cr_ & VDMA_CR_RS)) mm2s_started_ = false;  // no new frames; the one being sent ends
    mm2s_frames_to_irq_ = std::max(1u, (mm2s_cr_ >> VDMA_CR_IRQ_FRAME_COUNT_SHIFT) & 0xFFu);
  });
  regs_.compute(VDMA_MM2S_SR, [this](const RegisterEvent&) { return mm2s_status(); });
  regs_.on_write(VDMA_MM2S_FRMSTORE, [this](const RegisterEvent&) {
    mm2s_frmstore_ = std::clamp(mm2s_frmstore_, 1u, VDMA_MM2S_MAX_FRAMES);
  });
  regs_.on_write(VDMA_MM2S_VSIZE, [this](const RegisterEvent&) {
    if (!(mm2s_cr_ & VDMA_CR_RS)) return;
    // Checked by the reader as it starts (an error ends the run from a
    // process, not from inside the CPU's register access).
    mm2s_started_ = true;
    mm2s_frames_left_ = (mm2s_cr_ & VDMA_CR_FRAMECNT_EN) ? mm2s_frames_to_irq_ : 0;
    mm2s_kick_.notify(sc_core::SC_ZERO_TIME);
  });
  regs_.compute(VDMA_PARK_PTR, [this](const RegisterEvent& e) {
    return e.value | (buffer_ << VDMA_PARK_WR_STORE_SHIFT) |
           (mm2s_buffer_ << VDMA_PARK_RD_STORE_SHIFT);
  });
}

// The video output has the frame geometry of its timing; a firmware that
// programs another would get a stream no IP could take.
void Vdma::mm2s_check_geometry() {
  const Mm2sVideo& v = *video_;
  std::string problem;
  if (mm2s_hsize_ != v.width)
    problem = "HSIZE is " + std::to_string(mm2s_hsize_) + " bytes, a line is " +
              std::to_string(v.width) + " pixels of 1 byte";
  else if (mm2s_vsize_ != v.height)
    problem = "VSIZE is " + std::to_string(mm2s_vsize_) + " lines, a frame is " +
              std::to_string(v.height);
  else if (mm2s_stride_ < mm2s_hsize_)
    problem = "the stride " + std::to_string(mm2s_stride_) + " is below HSIZE " +
              std::to_string(mm2s_hsize_);
  else if (mm2s_hsize_ > config_.line_buffer.bytes)
    problem = "a line of " + std::to_string(mm2s_hsize_) + " bytes does not fit the " +
              std::to_string(config_.line_buffer.bytes) + "-byte line buffer";
  if (!problem.empty())
    report_error(kMsgRun, std::string(name()) + ": MM2S: " + problem +
                              ": the firmware programmed a frame the video output does not send");
}

void Vdma::mm2s_halt() {
  mm2s_started_ = false;
  mm2s_cr_ &= ~VDMA_CR_RS;
}

void Vdma::mm2s_reader() {
  while (true) {
    while (!mm2s_started_) wait(mm2s_kick_);
    if (!video_)
      report_error(kMsgRun, std::string(name()) +
                                ": MM2S started, but this VDMA has no read channel (it streams "
                                "only with camera.delivery: memory)");
    mm2s_check_geometry();
    // Circular: the buffers in turn; park: the one RdFrmPtrRef names.
    if (mm2s_cr_ & VDMA_CR_CIRCULAR)
      mm2s_buffer_ = mm2s_first_frame_ ? 0 : (mm2s_buffer_ + 1) % mm2s_frmstore_;
    else
      mm2s_buffer_ = std::min((regs_.get(VDMA_PARK_PTR) >> VDMA_PARK_RD_REF_SHIFT) & 0x1Fu,
                              mm2s_frmstore_ - 1);
    mm2s_first_frame_ = false;
    auto f = std::make_shared<Mm2sFrame>();
    f->address = regs_.get(VDMA_MM2S_START_ADDRESS(mm2s_buffer_));
    const std::optional<uint64_t> frame = video_->frame_of(f->address);
    if (!frame)
      report_error(kMsgRun, std::string(name()) + ": MM2S: frame buffer " + format_hex(f->address) +
                                " is not a frame of the frame store (camera.delivery: memory)");
    f->frame = *frame;
    const uint32_t hsize = mm2s_hsize_, vsize = mm2s_vsize_, stride = mm2s_stride_;
    f->pixels.assign(uint64_t{hsize} * vsize, 0);
    f->arrived.assign(vsize, 0);
    f->ready.assign(vsize, std::nullopt);
    if (mm2s_frames_left_ > 0 && --mm2s_frames_left_ == 0)
      mm2s_halt();  // FrameCntEn: this is the last frame; no more are read
    ++mm2s_sending_;
    mm2s_frames_.push_back(f);
    mm2s_line_.notify(sc_core::SC_ZERO_TIME);
    // Each line in bursts of max_burst_beats x the bus width, each issued
    // once the line buffer has room for it.
    for (uint32_t y = 0; y < vsize; ++y) {
      for (uint32_t x = 0; x < hsize;) {
        const uint32_t length = std::min<uint32_t>(master.burst_bytes(), hsize - x);
        while (mm2s_buffered_ + length > config_.line_buffer.bytes) wait(mm2s_room_);
        mm2s_buffered_ += length;
        if (mm2s_reads_in_flight_++ == 0 && mm2s_busy_wave_) mm2s_busy_wave_->set(1);
        const uint64_t address = uint64_t{f->address} + uint64_t{y} * stride + x;
        master.read(address, f->pixels.data() + uint64_t{y} * hsize + x, length,
                    [this, f, y, length, hsize](const tlm::tlm_generic_payload& gp,
                                                const sc_core::sc_time& at) {
                      if (gp.is_response_error()) {
                        mm2s_sr_ |= gp.get_response_status() == tlm::TLM_ADDRESS_ERROR_RESPONSE
                                        ? VDMA_SR_DEC_ERR
                                        : VDMA_SR_SLV_ERR;
                        report_error(kMsgRun, std::string(name()) + ": MM2S: frame " +
                                                  std::to_string(f->frame) + " line " +
                                                  std::to_string(y) + ": the read at " +
                                                  format_hex(gp.get_address()) + " failed (" +
                                                  gp.get_response_string() + ")");
                      }
                      if (--mm2s_reads_in_flight_ == 0 && mm2s_busy_wave_)
                        mm2s_busy_wave_->set(at, 0);
                      f->arrived[y] += length;
                      if (f->arrived[y] == hsize) {
                        f->ready[y] = at;
                        mm2s_line_.notify(at - sc_core::sc_time_stamp());
                      }
                    });
        x += length;
      }
    }
  }
}

void Vdma::mm2s_video() {
  const Mm2sVideo& v = *video_;
  const ClockDomain& clock = *video_clock_;
  while (true) {
    while (mm2s_frames_.empty()) wait(mm2s_line_);
    const std::shared_ptr<Mm2sFrame> f = mm2s_frames_.front();
    // The frame starts once its first line is whole in the line buffer, a
    // frame period after the previous frame's start.
    while (!f->ready[0] || *f->ready[0] > sc_core::sc_time_stamp()) {
      if (f->ready[0])
        wait(*f->ready[0] - sc_core::sc_time_stamp());
      else
        wait(mm2s_line_);
    }
    const uint64_t start_edge =
        std::max(clock.edge_at_or_after(*f->ready[0]), mm2s_next_start_edge_);
    mm2s_next_start_edge_ = start_edge + uint64_t{v.h_total} * v.v_total;
    const sc_core::sc_time start = clock.edge(start_edge);
    wait(start - sc_core::sc_time_stamp());
    if (v.on_start) v.on_start(f->frame, start);
    for (uint32_t y = 0; y < v.height; ++y) {
      const uint64_t line_edge = start_edge + uint64_t{y} * v.h_total;
      const sc_core::sc_time at = clock.edge(line_edge);
      wait(at - sc_core::sc_time_stamp());
      if (!f->ready[y] || *f->ready[y] > at)
        report_error(kMsgRun, std::string(name()) + ": MM2S underflow: frame " +
                                  std::to_string(f->frame) + " line " + std::to_string(y) +
                                  " was not whole in the " +
                                  std::to_string(config_.line_buffer.bytes) +
                                  "-byte line buffer at its first pixel's time " +
                                  format_duration(Duration{to_ps(at)}) + " (" +
                                  std::to_string(f->arrived[y]) + " of " + std::to_string(v.width) +
                                  " bytes read): the bus did not keep up with the video clock");
      // The margin of the lines after the first (the first sets the frame's start).
      if (y > 0) mm2s_min_lead_ps_ = std::min(mm2s_min_lead_ps_, to_ps(at - *f->ready[y]));
      VideoBeat beat;
      beat.frame = f->frame;
      beat.line = y;
      beat.first_pixel = 0;
      beat.count = v.width;
      beat.pixels = f->pixels.data() + uint64_t{y} * v.width;
      beat.start_of_frame = y == 0;
      beat.end_of_line = true;
      beat.pixel_clock = &clock;
      beat.first_edge = line_edge;
      for (VideoSink* sink : mm2s_sinks_) sink->on_video(beat);
      // The line's bytes leave the buffer as its last pixel goes out.
      wait(clock.edge(line_edge + v.width) - sc_core::sc_time_stamp());
      mm2s_buffered_ -= v.width;
      mm2s_room_.notify(sc_core::SC_ZERO_TIME);
    }
    const sc_core::sc_time end = sc_core::sc_time_stamp();
    mm2s_frames_.pop_front();
    --mm2s_sending_;
    mm2s_frames_counter_->add();
    if (v.on_end) v.on_end(f->frame, end);
    tracer_.complete(TraceCategory::Memory, mm2s_track_, "frame " + std::to_string(f->frame), start,
                     end, {{"frame", f->frame}, {"buffer", format_hex(f->address)}});
    if (--mm2s_frames_to_irq_ == 0) {
      mm2s_frames_to_irq_ = std::max(1u, (mm2s_cr_ >> VDMA_CR_IRQ_FRAME_COUNT_SHIFT) & 0xFFu);
      mm2s_sr_ |= VDMA_SR_FRMCNT_IRQ;
      if (mm2s_cr_ & VDMA_CR_FRMCNT_IRQ_EN) irq_mm2s.raise();
    }
  }
}

}  // namespace vp
