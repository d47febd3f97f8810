// The per-frame record behind frames.csv and metrics.json "frames": one row
// per frame with its start time and the times components report for it
// (readout end now; features, matches and pose as later IPs land). A frame
// is *done* when every column marked `required_for_done` is set; its
// latency is done - start. `on_done` lets the run stop after N frames.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <systemc>
#include <vector>

#include "vp/kernel/trace.h"

namespace vp {

class FrameTable {
 public:
  explicit FrameTable(Tracer& tracer);

  // Adds a time column "<name>" (written in ns); returns its index.
  int add_time_column(const std::string& name, bool required_for_done);

  // Adds a column of whole numbers "<name>" (a count such as features); never required.
  int add_count_column(const std::string& name);

  void start(uint64_t frame, const sc_core::sc_time& t);
  void set_time(uint64_t frame, int column, const sc_core::sc_time& t);
  void set_count(uint64_t frame, int column, uint64_t value);
  bool is_set(uint64_t frame, int column) const;
  bool has_started(uint64_t frame) const;
  // A time column's value minus the frame's start, if both are set.
  std::optional<uint64_t> since_start_ps(uint64_t frame, int column) const;
  // The frame will never be done: the firmware skipped it (drop_late_frames).
  // It no longer counts as in flight.
  void skip(uint64_t frame);

  std::function<void(uint64_t frame, const sc_core::sc_time& done)> on_done;

  uint64_t done_count() const { return done_count_; }
  uint64_t started_count() const { return rows_.size(); }
  uint64_t skipped_count() const { return skipped_count_; }
  // Frames started and neither done nor skipped.
  uint64_t in_flight_count() const { return rows_.size() - done_count_ - skipped_count_; }
  // frames.csv: frame,t_start_ns,<columns...>,t_done_ns,latency_ns; times in
  // ns with 3 decimals (exact to the ps); unknown cells empty.
  std::string csv() const;
  // metrics.json "frames": count (done frames), fps (done frames per second
  // between the first and last done time; null with fewer than 2), latency_ms.
  nlohmann::json summary() const;

 private:
  struct Row {
    std::optional<uint64_t> start_ps;
    std::vector<std::optional<uint64_t>> times_ps;  // a count column's value as it is
    std::optional<uint64_t> done_ps;
    bool skipped = false;
  };
  struct Column {
    std::string name;
    bool required;
    bool count = false;
  };
  Row& row(uint64_t frame);
  void check_done(uint64_t frame, Row& r);

  Tracer& tracer_;
  TraceTrack track_;
  std::vector<Column> columns_;
  std::map<uint64_t, Row> rows_;
  uint64_t done_count_ = 0;
  uint64_t skipped_count_ = 0;
};

}  // namespace vp
