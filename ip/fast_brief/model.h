// The FAST + BRIEF extractor IP (registers and record format in regs.h): it
// takes the camera's video stream, runs the datapath of stream_extractor.h
// on it (8 line buffers + the current line), and writes a 24-byte record per
// feature, then an end record, into its output FIFO, which the AXI DMA's
// S2MM channel takes as an AXI4-Stream. Timing (README.md): a feature's
// record enters the FIFO pipeline_latency pixel clocks after the pixel that
// completes its window, (x + 4, y + 4) in the frame's raster (the blanking
// included); the end record follows the frame's last decision.
#pragma once

#include <functional>
#include <systemc>
#include <tlm>
#include <vector>

#include "ip/fast_brief/config.h"
#include "ip/fast_brief/regs.h"
#include "ip/fast_brief/stream_extractor.h"
#include "vp/bus/device.h"
#include "vp/bus/stream_fifo.h"
#include "vp/camera/camera_config.h"
#include "vp/camera/video_stream.h"
#include "vp/periph/record_stream.h"

namespace vp {

// irq: a rising edge per interrupt.
class FastBriefIp : public Device, public VideoSink {
 public:
  StreamFifo output;  // the records, to the DMA's S2MM channel

  using Records = RecordStream<fast_brief_record>;
  using RecordTiming = Records::Timing;

  FastBriefIp(sc_core::sc_module_name name, const Services& services, const FastBriefConfig& config,
              const CameraConfig& camera);

  void on_video(const VideoBeat& beat) override;

  // frames.csv columns: the last feature of a frame in memory, and its feature count.
  int time_column() const { return records_.time_column(); }
  int count_column() const { return records_.count_column(); }
  // Each record once the DMA has it in memory (for tests and tools).
  std::function<void(const RecordTiming&)>& on_record_in_memory() {
    return records_.on_record_in_memory;
  }

 private:
  void start_frame(const VideoBeat& beat);
  Records::Hooks hooks();

  FastBriefConfig config_;
  fast_brief::StreamExtractor extractor_;
  std::vector<fast_brief::Feature> decided_;

  // Registers (in the bank).
  uint32_t &control_, &threshold_, &max_features_, &irq_status_;
  uint32_t &last_features_, &last_dropped_, &last_lost_, &last_frame_, &frames_done_;
  uint32_t status_flags_ = 0;  // STATUS's OVERFLOW and LOST

  TraceTrack track_;
  Records records_;
};

}  // namespace vp
