// AXI VDMA write channel (S2MM, registers in regs.h): takes the camera's
// video stream and writes each frame into one of up to 32 frame buffers in
// DDR through its AXI master on an HP port. Timing (README.md): a burst of
// max_burst_beats x bus width bytes is ready when its last pixel has been
// clocked in; bursts queue in the line buffer and go out in order, at most
// `outstanding` in flight; a frame is done at the response of its last
// write. A line that arrives while the line buffer cannot hold it is dropped
// whole (VDMASR.VDMAIntErr, vdma.dropped_lines), as the IP drops data its
// stalled write path cannot take.
//
// The read channel (MM2S), built when the platform streams frames from
// memory (camera.delivery: memory): reads frame buffers from DDR and sends
// them to the vision IPs as a video stream with a regular timing at the PL
// pixel clock, as an AXI4-Stream-to-video output behind it would (README.md).
#pragma once

#include <array>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <systemc>
#include <tlm>
#include <vector>

#include "vp/bus/axi_master.h"
#include "vp/bus/device.h"
#include "vp/camera/video_stream.h"
#include "vp/kernel/clock.h"
#include "vp/periph/vdma/vdma_config.h"

namespace vp {

// The read channel's output: the frames' video timing and what the platform
// learns of each frame sent.
struct Mm2sVideo {
  uint32_t width = 0, height = 0;     // active pixels and lines (one byte per pixel)
  uint32_t h_total = 0, v_total = 0;  // clocks per line and lines per frame, blanking included
  Frequency pixel_clock{1};           // the PL clock the stream runs at
  // The frame number a frame buffer holds (the frame store's), or nullopt:
  // not a frame of the store (the run ends, naming the address).
  std::function<std::optional<uint64_t>(uint32_t address)> frame_of;
  std::function<void(uint64_t frame, const sc_core::sc_time& first_pixel)> on_start;
  std::function<void(uint64_t frame, const sc_core::sc_time& last_pixel_out)> on_end;
};

// irq: s2mm_introut, irq_mm2s: mm2s_introut, a rising edge per interrupt.
class Vdma : public Device, public VideoSink {
 public:
  // S2MM writes and MM2S reads (the IP's two AXI masters merged into one HP
  // port, as the AXI DMA's are): bind to a bus port.
  AxiMasterPort master;
  InterruptLine irq_mm2s;

  // `mm2s`: the read channel's output (nullptr: no read channel, C_INCLUDE_MM2S = 0;
  // with one, the write channel has no input and adds no frames.csv column).
  Vdma(sc_core::sc_module_name name, const Services& services, const VdmaConfig& config,
       unsigned bus_bytes, const Mm2sVideo* mm2s = nullptr);

  // The read channel's stream into `sink` (the vision IPs' input).
  void subscribe_mm2s(VideoSink& sink) { mm2s_sinks_.push_back(&sink); }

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

  // The read channel: frames read line by line into the line buffer, each
  // line sent at its time on the video clock once whole (vdma_mm2s.cpp).
  struct Mm2sFrame {
    uint64_t frame = 0;
    uint32_t address = 0;
    std::vector<uint8_t> pixels;                         // width x height
    std::vector<uint32_t> arrived;                       // bytes of each line read so far
    std::vector<std::optional<sc_core::sc_time>> ready;  // each line whole in the buffer
    bool last = false;                                   // the channel halts after it (FrameCntEn)
  };
  void mm2s_control();
  uint32_t mm2s_status() const;
  void mm2s_check_geometry();
  void mm2s_reader();
  void mm2s_video();
  void mm2s_halt();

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
  static constexpr size_t kSpareBuffers = 8;
  std::vector<std::vector<uint8_t>> spare_buffers_;  // written bursts' buffers, for reuse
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

  // The read channel.
  std::optional<Mm2sVideo> video_;
  std::optional<ClockDomain> video_clock_;
  uint32_t &mm2s_cr_, &mm2s_sr_, &mm2s_frmstore_, &mm2s_vsize_, &mm2s_hsize_, &mm2s_stride_;
  bool mm2s_started_ = false;  // VSIZE written while RS; reading frames
  bool mm2s_first_frame_ = true;
  uint32_t mm2s_buffer_ = 0;       // the buffer being read (RdFrmStore)
  uint32_t mm2s_frames_left_ = 0;  // FrameCntEn: frames to read before halting
  uint32_t mm2s_frames_to_irq_ = 1;
  uint64_t mm2s_buffered_ = 0;  // line-buffer bytes: requested and not yet sent
  unsigned mm2s_sending_ = 0;   // frames read or being sent
  sc_core::sc_event mm2s_kick_, mm2s_room_, mm2s_line_;
  std::deque<std::shared_ptr<Mm2sFrame>> mm2s_frames_;
  uint64_t mm2s_next_start_edge_ = 0;  // a frame period after the previous frame's start
  std::vector<VideoSink*> mm2s_sinks_;
  Counter* mm2s_frames_counter_ = nullptr;
  uint64_t mm2s_min_lead_ps_ =
      UINT64_MAX;  // least time a line (after the first) was whole before its first pixel
  TraceTrack mm2s_track_;
  // waves.vcd: the write channel with a frame's bursts issued and not all complete.
  WaveSignal* s2mm_busy_wave_ = wave("s2mm.busy");
  // waves.vcd: the read channel with bursts issued and not all answered.
  uint64_t mm2s_reads_in_flight_ = 0;
  WaveSignal* mm2s_busy_wave_ = wave("mm2s.busy");
};

}  // namespace vp
