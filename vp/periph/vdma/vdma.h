// AXI VDMA write channel (S2MM, registers in regs.h): takes the camera's
// video stream and writes each frame into one of up to 32 frame buffers in
// DDR through its AXI master on an HP port. Timing (README.md): a burst of
// max_burst_beats x bus width bytes is ready when its last pixel has been
// clocked in; bursts queue in the line buffer and go out in order, at most
// `outstanding` in flight; a frame is done at the response of its last
// write. A line that arrives while the line buffer cannot hold it is dropped
// whole (VDMASR.VDMAIntErr, vdma.dropped_lines), as the IP drops data its
// stalled write path cannot take.
#pragma once

#include <array>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <systemc>
#include <tlm>
#include <vector>

#include "vp/bus/axi_master.h"
#include "vp/bus/device.h"
#include "vp/camera/video_stream.h"
#include "vp/periph/vdma/vdma_config.h"

namespace vp {

// irq: s2mm_introut, a rising edge per interrupt.
class Vdma : public Device, public VideoSink {
 public:
  AxiMasterPort master;  // S2MM writes: bind to a bus port

  Vdma(sc_core::sc_module_name name, const Services& services, const VdmaConfig& config,
       unsigned bus_bytes);

  void on_video(const VideoBeat& beat) override;

  uint64_t frames_written() const { return frames_written_; }
  // The frame buffer a camera frame went to (for tests reading DDR), if written.
  std::optional<uint64_t> buffer_of(uint64_t camera_frame) const;

 private:
  struct Burst {
    sc_core::sc_time ready;  // its last byte has been clocked in
    uint64_t address;
    std::vector<uint8_t> data;
    uint64_t frame;
  };
  struct FrameProgress {
    uint64_t queued = 0, completed = 0;
    bool closed = false;  // no more bursts will be queued for it
    bool issued = false;
    sc_core::sc_time first_issue, last_response;
    uint64_t buffer_address = 0;
  };

  uint32_t status() const;
  uint32_t start_address(uint32_t buffer) const;
  uint32_t park_ref() const;
  uint32_t frames_per_interrupt() const;
  void reset();
  void start_frame(uint64_t frame);
  void close_frame(uint64_t frame);
  void flag(uint32_t error_bits);
  void queue_burst(const VideoBeat& beat, uint32_t last_index);
  void maybe_done(uint64_t frame);
  void writer();
  void completions();

  VdmaConfig config_;

  // Registers (in the bank).
  uint32_t &cr_, &sr_, &frmstore_, &vsize_, &hsize_, &stride_;
  bool started_ = false;  // VSIZE written while RS

  // The frame being received.
  bool in_frame_ = false;
  uint64_t frame_ = 0;
  uint32_t buffer_ = 0;  // its frame-buffer index
  bool first_frame_ = true;
  uint32_t line_ = 0;          // lines of it seen
  bool line_dropped_ = false;  // the current line is being dropped
  bool late_flagged_ = false;
  uint32_t stream_lines_ = 0;  // lines the camera sent in the current frame
  // A geometry error (VDMASR bits): flagged, and with stop_on_geometry_error the end of the run.
  void geometry_error(uint32_t bit, uint64_t frame, const std::string& what);
  std::vector<uint8_t> assembling_;  // the burst being filled
  uint64_t assembling_address_ = 0;
  uint32_t line_bytes_ = 0;  // bytes of the current line taken
  uint32_t frames_to_irq_ = 1;

  std::deque<Burst> queue_;
  uint64_t fifo_bytes_ = 0;  // bytes in the line buffer (queued, not yet accepted by the bus)
  sc_core::sc_event queued_;
  std::map<uint64_t, FrameProgress> progress_;
  std::map<uint64_t, uint64_t> buffer_of_frame_;
  std::multimap<sc_core::sc_time, uint64_t> finishing_;  // frame done at a time
  sc_core::sc_event finishing_event_;

  int vdma_column_;
  uint64_t frames_written_ = 0;
  Counter& dropped_lines_;
  Counter& frames_counter_;
  uint64_t stall_ps_ = 0, max_fifo_ = 0;  // summed wait for the bus; largest backlog
  TraceTrack track_;
};

}  // namespace vp
