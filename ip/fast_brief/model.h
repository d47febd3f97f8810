// The FAST + BRIEF extractor IP (registers and record format in regs.h): it
// takes the camera's video stream, runs the datapath of stream_extractor.h
// on it (8 line buffers + the current line), and writes a 24-byte record per
// feature, then an end record, into its output FIFO, which the AXI DMA's
// S2MM channel takes as an AXI4-Stream. Timing (README.md): a feature's
// record enters the FIFO pipeline_latency pixel clocks after the pixel that
// completes its window, (x + 4, y + 4) in the frame's raster (the blanking
// included); the end record follows the frame's last decision.
#pragma once

#include <deque>
#include <functional>
#include <memory>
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

namespace vp {

// irq: a rising edge per interrupt.
class FastBriefIp : public Device, public VideoSink {
 public:
  StreamFifo output;  // the records, to the DMA's S2MM channel

  // Each record once the DMA has it in memory: when it entered the FIFO and
  // when its last byte's write was answered (for tests and tools).
  struct RecordTiming {
    uint64_t frame;
    fast_brief_record record;
    sc_core::sc_time entered, in_memory;
  };
  std::function<void(const RecordTiming&)> on_record_in_memory;

  FastBriefIp(sc_core::sc_module_name name, const Services& services, const FastBriefConfig& config,
              const CameraConfig& camera);

  void on_video(const VideoBeat& beat) override;

  // frames.csv columns: the last feature of a frame in memory, and its feature count.
  int time_column() const { return time_column_; }
  int count_column() const { return count_column_; }

 private:
  struct Frame {  // a frame being processed, from its start to its list in memory
    uint64_t number = 0;
    sc_core::sc_time start;
    unsigned max_features = 0;
    uint32_t sent = 0, dropped = 0, lost = 0;
    sc_core::sc_time last_feature_in_memory;
  };
  struct Pending {  // a record waiting for its time to enter the FIFO
    sc_core::sc_time at;
    fast_brief_record record;
    std::shared_ptr<Frame> frame;
  };
  struct InFlight {  // a record in the FIFO or on its way to memory
    uint64_t stream_end;
    fast_brief_record record;
    sc_core::sc_time entered;
    std::shared_ptr<Frame> frame;
  };

  void start_frame(const VideoBeat& beat);
  sc_core::sc_time decision_time(uint64_t x, uint64_t y) const;
  void emitter();
  void enter(const Pending& p);
  void delivered(uint64_t position, const sc_core::sc_time& at);
  void raise(uint32_t irq_bits);

  FastBriefConfig config_;
  uint64_t h_total_;
  fast_brief::StreamExtractor extractor_;
  std::vector<fast_brief::Feature> decided_;

  // Registers (in the bank).
  uint32_t &control_, &threshold_, &max_features_, &irq_status_;
  uint32_t &last_features_, &last_dropped_, &last_lost_, &last_frame_, &frames_done_;
  uint32_t status_flags_ = 0;  // STATUS's OVERFLOW and LOST
  unsigned frames_busy_ = 0;   // frames started whose end record has not entered the FIFO
  bool skipped_ = false;       // the last start of frame was skipped

  // The frame on the input.
  std::shared_ptr<Frame> in_frame_;
  const ClockDomain* pixel_clock_ = nullptr;
  uint64_t frame_edge_ = 0;  // pixel-clock edge of its pixel (0, 0)

  std::deque<Pending> pending_;
  sc_core::sc_event pending_event_;
  std::deque<InFlight> in_flight_;

  int time_column_, count_column_;
  Counter &frames_counter_, &features_, &dropped_, &lost_, &skipped_frames_;
  Histogram &features_per_frame_, &list_latency_;
  uint64_t stream_bytes_ = 0, max_fifo_bytes_ = 0;
  TraceTrack track_;
  WaveSignal* busy_wave_ = wave("busy");  // waves.vcd: a frame in progress
};

}  // namespace vp
