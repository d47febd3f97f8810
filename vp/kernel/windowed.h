// Per-window activity and levels for counter tracks: busy time and bytes of
// intervals, or the time-average of a level, over fixed windows of simulated
// time, split exactly at window edges. Attached to its counter track, a
// window is written to the trace once simulated time has passed it (two
// windows on for activity, whose intervals may start a clock edge before the
// present; at once for levels, which change in time order), so memory stays
// flat however long the run is; emit() writes the rest when the run ends.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <systemc>

#include "trace.h"

namespace vp {

// Where a counter's windows go.
struct CounterTarget {
  Tracer* tracer = nullptr;
  TraceCategory category{};
  TraceTrack track{};
  std::string name;
};

// Without `recording` (its trace category is off) nothing is kept.
class WindowedActivity {
 public:
  WindowedActivity(uint64_t window_ps, bool recording)
      : window_ps_(window_ps), recording_(recording) {}

  // "<name> bandwidth" (MB/s) and "<name> utilization" (busy fraction)
  // counters at each window's start on `track`; zero after idle gaps.
  void attach(Tracer& tracer, TraceCategory category, TraceTrack track, std::string name);

  // Activity over [start_ps, end_ps) moving `bytes`, spread evenly in time.
  // Throws std::logic_error if it starts in a window already written.
  void add(uint64_t start_ps, uint64_t end_ps, uint64_t bytes);

  // Writes the windows not written yet; the run ended at `end_ps`.
  void emit(uint64_t end_ps);

 private:
  struct Window {
    double busy_ps = 0;
    double bytes = 0;
  };
  void write_before(uint64_t window);  // every kept window below `window`
  void write_zero(uint64_t window);
  uint64_t window_ps_;
  bool recording_;
  CounterTarget target_;
  std::string bandwidth_name_, utilization_name_;  // the two counters, named once
  std::map<uint64_t, Window> windows_;
  uint64_t written_below_ = 0;  // windows below this index are in the trace
  bool have_previous_ = false;
  uint64_t previous_ = 0;  // the last window written
};

// A level (queue depth, outstanding count) averaged over fixed windows of
// simulated time: the integral of the level over each window / its length.
class WindowedLevel {
 public:
  WindowedLevel(uint64_t window_ps, bool recording)
      : window_ps_(window_ps), recording_(recording) {}
  // "<name>" counters (series `series`) at each window's start on `track`.
  void attach(Tracer& tracer, TraceCategory category, TraceTrack track, std::string name,
              const char* series);
  // The level becomes `level` at `at_ps` (calls in non-decreasing time).
  void set(uint64_t at_ps, double level);
  // Writes the windows not written yet; the run ended at `end_ps`.
  void emit(uint64_t end_ps);

 private:
  void accumulate(uint64_t until_ps);
  void write_before(uint64_t window);
  uint64_t window_ps_;
  bool recording_;
  CounterTarget target_;
  const char* series_ = "";
  uint64_t last_ps_ = 0;
  double level_ = 0;
  std::map<uint64_t, double> area_;  // window -> integral of level over ps
  bool have_previous_ = false;
  uint64_t previous_ = 0;
};

}  // namespace vp
