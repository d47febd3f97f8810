// The BRIEF correlator IP (registers in regs.h): N cores on the camera's
// stream. Slots (a descriptor, a window, enable) are loaded over AXI4-Lite
// between frames and taken at the start of the frame after ARM; each served
// slot's result (smallest Hamming distance, its position, first in raster
// order on ties) is readable from the time its window's last pixel has gone
// through the pipeline (README.md):
//   t = edge(frame start + (y1 + 4) * h_total + (x1 + 4) + 1 + popcount stages + 1)
// and the DONE interrupt comes with the last of them. Without the scheduler
// at most N enabled slots are served (in slot order); with it, a core serves
// several slots whose windows share no row.
#pragma once

#include <array>
#include <functional>
#include <systemc>
#include <tlm>
#include <vector>

#include "ip/correlator/config.h"
#include "ip/correlator/popcount.h"
#include "ip/correlator/regs.h"
#include "ip/correlator/stream_correlator.h"
#include "vp/bus/device.h"
#include "vp/camera/camera_config.h"
#include "vp/camera/video_stream.h"

namespace vp {

// irq: DONE, a rising edge per interrupt.
class CorrelatorIp : public Device, public VideoSink {
 public:
  CorrelatorIp(sc_core::sc_module_name name, const Services& services,
               const CorrelatorConfig& config, const CameraConfig& camera);

  void on_video(const VideoBeat& beat) override;

  // Pixel clocks from a window's last decision position to its result.
  uint64_t latency_clocks() const { return 1 + static_cast<uint64_t>(variant_->stages) + 1; }

 private:
  uint32_t slot_register(unsigned slot, uint32_t reg) const {
    return regs_.get(CORR_SLOT(slot) + reg);
  }
  uint32_t result(unsigned slot, uint32_t reg, const sc_core::sc_time& at) const;
  void start_frame(const VideoBeat& beat);
  void assign_cores(const std::vector<correlator::Window>& windows);
  void done();

  CorrelatorConfig config_;
  const correlator::PopcountVariant* variant_;
  uint64_t h_total_;
  int width_, height_;
  correlator::StreamCorrelator engine_;

  // Registers (in the bank).
  uint32_t &control_, &irq_status_, &frame_id_, &active_;
  bool armed_ = false, busy_ = false, done_ = false, unscheduled_ = false;

  // The frame being searched: which slots it serves, their cores and result times.
  bool in_frame_ = false;
  std::vector<int> engine_index_;  // per slot: its index in the engine, -1 if not served
  std::vector<uint32_t> core_;     // per slot
  std::vector<sc_core::sc_time> ready_;
  sc_core::sc_time frame_start_, last_ready_;
  sc_core::sc_event done_event_;

  Counter& frames_counter_;
  Histogram &active_per_frame_, &window_pixels_, &result_time_;
  TraceTrack track_;
  WaveSignal* busy_wave_ = wave("busy");  // waves.vcd: STATUS.BUSY
  WaveSignal* done_wave_ = wave("done");  // and STATUS.DONE
};

}  // namespace vp
