// The output side of a streaming vision IP that writes a list of records a
// frame (the FAST + BRIEF and HOOFR extractors): the records it decides on
// the pixel stream enter its output FIFO at their times, each frame's list
// ends with an end record, and the AXI DMA's S2MM channel takes the FIFO to
// memory. The rules every such IP follows, written once:
//  - A frame starts only with room in the FIFO for one record and its end
//    record, beside the end records still waiting to enter; with less, the
//    output has not been drained and the frame is skipped (STATUS.SKIPPED),
//    so that every list that starts also ends.
//  - A frame cut short by the next start of frame is abandoned.
//  - Records beyond the frame's limit (taken at its start) are dropped: the
//    first ones in output order are kept.
//  - The FIFO keeps room for the end record: a record that would leave none
//    is lost.
//  - OVERFLOW is raised once a frame, at its first record dropped or lost;
//    FRAME when its end record enters the FIFO.
//  - A record is in memory when the DMA's write of its last byte is
//    answered; a frame's list time (frames.csv) is its last record's, or
//    with none, its end record's.
// The IP keeps its registers and its algorithm; it hands records in with
// emit()/emit_end() and says what is IP-specific through Hooks.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <systemc>

#include "vp/bus/device.h"
#include "vp/bus/stream_fifo.h"
#include "vp/camera/video_stream.h"
#include "vp/kernel/clock.h"

namespace vp {

struct NoFrameData {};

enum class RecordEvent { FrameDone, Overflow };

// An IP's interrupt bits for the stream's events: IRQ_STATUS's bit and the
// CONTROL bit that enables its interrupt.
struct RecordInterrupts {
  uint32_t frame_status, frame_enable, overflow_status, overflow_enable;
};

// Sets `event`'s IRQ_STATUS bit, and raises `irq` when CONTROL enables it.
inline void raise_record_event(RecordEvent event, const RecordInterrupts& bits,
                               uint32_t& irq_status, uint32_t control, const InterruptLine& irq) {
  const bool frame = event == RecordEvent::FrameDone;
  irq_status |= frame ? bits.frame_status : bits.overflow_status;
  if (control & (frame ? bits.frame_enable : bits.overflow_enable)) irq.raise();
}

// metrics.json's leaves and frames.csv's columns for an IP's record stream.
struct RecordStreamNames {
  std::string records;       // counter: records sent ("features")
  std::string per_frame;     // histogram: records sent a frame
  std::string in_memory_ms;  // histogram: frame start to its list in memory
  std::string max_fifo;      // value: the most bytes in the FIFO at once
  std::string time_column;   // frames.csv: the list's time
  std::string count_column;  // frames.csv: records sent
};

template <class Record, class FrameData = NoFrameData>
class RecordStream : public sc_core::sc_module {
 public:
  // A frame being processed, from its start to its list in memory.
  struct Frame : FrameData {
    uint64_t number = 0;
    sc_core::sc_time start;
    unsigned max_records = 0;
    uint32_t sent = 0, dropped = 0, lost = 0;
    sc_core::sc_time last_record_in_memory;
  };
  // A record once the DMA has it in memory: when it entered the FIFO and
  // when its last byte's write was answered (for tests and tools).
  struct Timing {
    uint64_t frame;
    Record record;
    sc_core::sc_time entered, in_memory;
  };
  struct Hooks {
    std::function<void(RecordEvent)> raise;
    // The end record's fields, from the frame's counts.
    std::function<void(Record& end, const Frame&)> seal_end;
    // The end record has entered the FIFO: the IP's registers and figures.
    std::function<void(const Frame&)> frame_entered;
    // The whole list is in memory at `at` (the IP's trace of the frame).
    std::function<void(const Frame&, const sc_core::sc_time& at)> list_in_memory;
  };
  std::function<void(const Timing&)> on_record_in_memory;

  // `device`: the IP's instance name (its figures' prefix); `h_total`: the
  // camera's clocks a line; `pipeline_latency`: pixel clocks from a
  // decision's pixel to its record entering the FIFO.
  RecordStream(sc_core::sc_module_name name, const std::string& device, const Services& services,
               StreamFifo& output, uint64_t h_total, uint64_t pipeline_latency,
               const RecordStreamNames& names, WaveSignal* busy_wave, Hooks hooks)
      : sc_core::sc_module(name),
        output_(output),
        h_total_(h_total),
        pipeline_latency_(pipeline_latency),
        hooks_(std::move(hooks)),
        frames_(services.frames),
        busy_wave_(busy_wave),
        time_column_(frames_.add_time_column(names.time_column, true)),
        count_column_(frames_.add_count_column(names.count_column)),
        frames_counter_(services.stats.counter(device + ".frames")),
        records_(services.stats.counter(device + "." + names.records)),
        dropped_(services.stats.counter(device + ".dropped")),
        lost_(services.stats.counter(device + ".lost")),
        skipped_frames_(services.stats.counter(device + ".skipped_frames")),
        per_frame_(services.stats.histogram(device + "." + names.per_frame)),
        list_latency_(services.stats.histogram(device + "." + names.in_memory_ms, 1e-9)) {
    output_.producer_paced = false;  // records go in whole; the DMA takes them at its beat rate
    output_.on_delivered = [this](uint64_t position, const sc_core::sc_time& at) {
      delivered(position, at);
    };
    services.stats.value(device + ".stream_bytes", [this] { return stream_bytes_; });
    services.stats.value(device + "." + names.max_fifo, [this] { return max_fifo_bytes_; });
    SC_HAS_PROCESS(RecordStream);
    SC_THREAD(emitter);
  }

  // A start of frame: abandons the frame on the input, then starts `beat`'s
  // frame unless the FIFO has no room for it. The frame, or nullptr when
  // skipped.
  Frame* begin_frame(const VideoBeat& beat, unsigned max_records) {
    abandon_frame();
    size_t ends_pending = 0;
    for (const Pending& p : pending_) ends_pending += p.end;
    skipped_ = output_.space() < (2 + ends_pending) * sizeof(Record);
    if (skipped_) {
      skipped_frames_.add();
      return nullptr;
    }
    in_frame_ = std::make_shared<Frame>();
    in_frame_->number = beat.frame;
    in_frame_->start = beat.pixel_time(0);
    in_frame_->max_records = max_records;
    pixel_clock_ = beat.pixel_clock;
    frame_edge_ = beat.first_edge;
    ++frames_busy_;
    if (busy_wave_) busy_wave_->set(1);
    return in_frame_.get();
  }
  // No frame on the input any more (disabled at a start of frame).
  void abandon_frame() {
    if (in_frame_) --frames_busy_;
    in_frame_.reset();
  }
  Frame* frame() const { return in_frame_.get(); }

  // The pixel-clock edge of raster position (x, y) of the input frame
  // (blanking included), then the pipeline.
  sc_core::sc_time decision_time(uint64_t x, uint64_t y) const {
    return pixel_clock_->edge(frame_edge_ + y * h_total_ + x + pipeline_latency_);
  }

  // A record of the input frame, to enter the FIFO at `at` (times never decrease).
  void emit(const sc_core::sc_time& at, const Record& record) { push(at, record, false); }
  // Its end record; the frame leaves the input.
  void emit_end(const sc_core::sc_time& at, const Record& record) {
    push(at, record, true);
    in_frame_.reset();
  }

  // frames.csv's columns: the list's time, its record count.
  int time_column() const { return time_column_; }
  int count_column() const { return count_column_; }
  bool busy() const { return frames_busy_ > 0; }  // a frame's end record has yet to enter
  bool skipped() const { return skipped_; }       // the last start of frame was skipped

 private:
  struct Pending {  // a record waiting for its time to enter the FIFO
    sc_core::sc_time at;
    Record record;
    bool end;
    std::shared_ptr<Frame> frame;
  };
  struct InFlight {  // a record in the FIFO or on its way to memory
    uint64_t stream_end;
    Record record;
    bool end;
    sc_core::sc_time entered;
    std::shared_ptr<Frame> frame;
  };

  void push(const sc_core::sc_time& at, const Record& record, bool end) {
    pending_.push_back({at, record, end, in_frame_});
    pending_event_.notify(sc_core::SC_ZERO_TIME);
  }

  void emitter() {
    while (true) {
      while (pending_.empty()) wait(pending_event_);
      const sc_core::sc_time now = sc_core::sc_time_stamp();
      if (pending_.front().at > now) {
        wait(pending_.front().at - now);
        continue;
      }
      const Pending p = pending_.front();
      pending_.pop_front();
      enter(p);
    }
  }

  void enter(const Pending& p) {
    Frame& f = *p.frame;
    Record r = p.record;
    if (!p.end) {
      const bool full = f.sent >= f.max_records;
      if (full || output_.space() < 2 * sizeof(Record)) {
        if (f.dropped + f.lost == 0) hooks_.raise(RecordEvent::Overflow);
        (full ? f.dropped : f.lost)++;
        (full ? dropped_ : lost_).add();
        return;
      }
      ++f.sent;
      records_.add();
    } else {
      hooks_.seal_end(r, f);
    }
    output_.push(reinterpret_cast<const uint8_t*>(&r), sizeof(Record), p.end);
    in_flight_.push_back({output_.pushed_total(), r, p.end, sc_core::sc_time_stamp(), p.frame});
    max_fifo_bytes_ = std::max<uint64_t>(max_fifo_bytes_, output_.size());
    if (!p.end) return;
    hooks_.frame_entered(f);
    --frames_busy_;
    if (busy_wave_) busy_wave_->set(frames_busy_ > 0);
    frames_counter_.add();
    per_frame_.add(f.sent);
    hooks_.raise(RecordEvent::FrameDone);
  }

  void delivered(uint64_t position, const sc_core::sc_time& at) {
    while (!in_flight_.empty() && in_flight_.front().stream_end <= position) {
      const InFlight r = in_flight_.front();
      in_flight_.pop_front();
      stream_bytes_ += sizeof(Record);
      if (on_record_in_memory) on_record_in_memory({r.frame->number, r.record, r.entered, at});
      Frame& f = *r.frame;
      if (!r.end) {
        f.last_record_in_memory = at;
        continue;
      }
      const sc_core::sc_time t = f.sent ? f.last_record_in_memory : at;
      frames_.set_count(f.number, count_column_, f.sent);
      frames_.set_time(f.number, time_column_, t);
      list_latency_.add(to_ps(t - f.start));
      hooks_.list_in_memory(f, at);
    }
  }

  StreamFifo& output_;
  uint64_t h_total_;
  uint64_t pipeline_latency_;
  Hooks hooks_;
  FrameTable& frames_;
  WaveSignal* busy_wave_;

  std::shared_ptr<Frame> in_frame_;
  const ClockDomain* pixel_clock_ = nullptr;
  uint64_t frame_edge_ = 0;  // pixel-clock edge of the input frame's pixel (0, 0)
  unsigned frames_busy_ = 0;
  bool skipped_ = false;

  std::deque<Pending> pending_;
  sc_core::sc_event pending_event_;
  std::deque<InFlight> in_flight_;

  int time_column_, count_column_;
  Counter &frames_counter_, &records_, &dropped_, &lost_, &skipped_frames_;
  Histogram &per_frame_, &list_latency_;
  uint64_t stream_bytes_ = 0, max_fifo_bytes_ = 0;
};

}  // namespace vp
