// The HOOFR extractor IP (registers and record format in regs.h): it takes
// the camera's video stream and runs the extraction of core.h on it as the
// lines arrive, a cell row at a time: corners, bucketing and the Hessian on
// 7 line buffers, descriptors on 60 line buffers (a keypoint's 61 x 61
// neighbourhood), the per-cell top-K once a cell row's last keypoint is
// decided. The cell row's records then enter the record buffer, which the
// AXI DMA's S2MM channel takes as an AXI4-Stream; the end record follows the
// last cell row. Timing: README.md.
#pragma once

#include <functional>
#include <systemc>
#include <vector>

#include "ip/hoofr_extract/config.h"
#include "ip/hoofr_extract/core.h"
#include "ip/hoofr_extract/regs.h"
#include "vp/bus/device.h"
#include "vp/bus/stream_fifo.h"
#include "vp/camera/camera_config.h"
#include "vp/camera/video_stream.h"
#include "vp/periph/record_stream.h"

namespace vp {

// irq: a rising edge per interrupt.
class HoofrExtractIp : public Device, public VideoSink {
 public:
  StreamFifo output;  // the records, to the DMA's S2MM channel

  // What the record stream keeps of a frame beside its counts.
  struct FrameData {
    hoofr::Config algorithm;
    uint32_t corners = 0, full_cells = 0;
  };
  using Records = RecordStream<hoofr_record, FrameData>;
  using RecordTiming = Records::Timing;

  HoofrExtractIp(sc_core::sc_module_name name, const Services& services,
                 const HoofrExtractConfig& config, const CameraConfig& camera);

  void on_video(const VideoBeat& beat) override;

  // frames.csv columns: the last keypoint of a frame in memory, and its keypoint count.
  int time_column() const { return records_.time_column(); }
  int count_column() const { return records_.count_column(); }
  // Each record once the DMA has it in memory (for tests and tools).
  std::function<void(const RecordTiming&)>& on_record_in_memory() {
    return records_.on_record_in_memory;
  }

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
  void start_frame(const VideoBeat& beat);
  void finish_cell_row(int cy);
  Records::Hooks hooks();

  HoofrExtractConfig config_;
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

  Histogram& corners_per_frame_;
  TraceTrack track_;
  Records records_;
};

}  // namespace vp
