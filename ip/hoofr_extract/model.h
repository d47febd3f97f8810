// The HOOFR extractor IP (registers and record format in regs.h): it takes
// the camera's video stream and runs the extraction of core.h on it as the
// lines arrive, a cell row at a time: corners, bucketing and the Hessian on
// 7 line buffers, descriptors on 60 line buffers (a keypoint's 61 x 61
// neighbourhood), the per-cell top-K once a cell row's last keypoint is
// decided. The cell row's records then enter the record buffer, which the
// AXI DMA's S2MM channel takes as an AXI4-Stream; the end record follows the
// last cell row. Timing: README.md.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <systemc>
#include <vector>

#include "ip/hoofr_extract/config.h"
#include "ip/hoofr_extract/core.h"
#include "ip/hoofr_extract/regs.h"
#include "vp/bus/device.h"
#include "vp/bus/stream_fifo.h"
#include "vp/camera/camera_config.h"
#include "vp/camera/video_stream.h"

namespace vp {

// irq: a rising edge per interrupt.
class HoofrExtractIp : public Device, public VideoSink {
 public:
  StreamFifo output;  // the records, to the DMA's S2MM channel

  // Each record once the DMA has it in memory: when it entered the buffer
  // and when its last byte's write was answered (for tests and tools).
  struct RecordTiming {
    uint64_t frame;
    hoofr_record record;
    sc_core::sc_time entered, in_memory;
  };
  std::function<void(const RecordTiming&)> on_record_in_memory;

  HoofrExtractIp(sc_core::sc_module_name name, const Services& services,
                 const HoofrExtractConfig& config, const CameraConfig& camera);

  void on_video(const VideoBeat& beat) override;

  // frames.csv columns: the last keypoint of a frame in memory, and its keypoint count.
  int time_column() const { return time_column_; }
  int count_column() const { return count_column_; }

  // The raster position (x, y) at which cell row cy's last keypoint is
  // decided (its descriptor's last pixel): (width - border - 1 + reach,
  // row_end(cy) - 1 + reach).
  uint64_t decision_x() const;
  uint64_t decision_y(int cell_row) const;

  // Line buffers the datapath needs (60 lines of the frame's width) and
  // their BRAM18 count (one per line: each is read every clock).
  static constexpr unsigned kLineBuffers = 2 * hoofr::kDescriptorReach;
  uint64_t line_buffer_bytes() const;
  uint64_t line_buffer_bram18() const;

 private:
  struct Frame {  // a frame being processed, from its start to its list in memory
    uint64_t number = 0;
    sc_core::sc_time start;
    hoofr::Config algorithm;
    unsigned max_keypoints = 0;
    uint32_t sent = 0, dropped = 0, lost = 0, corners = 0, full_cells = 0;
    sc_core::sc_time last_keypoint_in_memory;
  };
  struct Pending {  // a record waiting for its time to enter the buffer
    sc_core::sc_time at;
    hoofr_record record;
    std::shared_ptr<Frame> frame;
  };
  struct InFlight {  // a record in the buffer or on its way to memory
    uint64_t stream_end;
    hoofr_record record;
    sc_core::sc_time entered;
    std::shared_ptr<Frame> frame;
  };

  void start_frame(const VideoBeat& beat);
  void finish_cell_row(int cy);
  sc_core::sc_time decision_time(uint64_t x, uint64_t y) const;
  void emitter();
  void enter(const Pending& p);
  void delivered(uint64_t position, const sc_core::sc_time& at);
  void raise(uint32_t irq_bits);

  HoofrExtractConfig config_;
  uint64_t h_total_;
  int width_, height_;
  hoofr::Grid grid_;
  std::vector<uint8_t> image_;  // the frame as it arrives (the line buffers' contents, whole)
  hoofr::Integral integral_;
  int lines_in_ = 0;       // complete lines of the frame so far
  int next_cell_row_ = 0;  // the next cell row to finish
  std::vector<hoofr::Keypoint> row_keypoints_;

  // Registers (in the bank).
  uint32_t &control_, &threshold_, &top_k_, &max_keypoints_, &irq_status_;
  uint32_t &last_keypoints_, &last_corners_, &last_full_cells_, &last_dropped_, &last_lost_,
      &last_frame_, &frames_done_;
  uint32_t status_flags_ = 0;  // STATUS's OVERFLOW, LOST and CELL_FULL
  unsigned frames_busy_ = 0;   // frames started whose end record has not entered the buffer
  bool skipped_ = false;       // the last start of frame was skipped

  std::shared_ptr<Frame> in_frame_;
  const ClockDomain* pixel_clock_ = nullptr;
  uint64_t frame_edge_ = 0;  // pixel-clock edge of its pixel (0, 0)

  std::deque<Pending> pending_;
  sc_core::sc_event pending_event_;
  std::deque<InFlight> in_flight_;

  int time_column_, count_column_;
  Counter &frames_counter_, &keypoints_, &dropped_, &lost_, &skipped_frames_;
  Histogram &keypoints_per_frame_, &corners_per_frame_, &list_latency_;
  uint64_t stream_bytes_ = 0, max_buffer_bytes_ = 0;
  TraceTrack track_;
  WaveSignal* busy_wave_ = wave("busy");  // waves.vcd: a frame in progress
};

}  // namespace vp
