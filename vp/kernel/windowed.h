// Per-window activity for counter tracks: busy time and bytes of intervals,
// split exactly across fixed windows of simulated time. Windows are emitted
// as counter events at the end (after the last interval is known), so the
// order in which intervals arrive does not matter.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <systemc>

#include "trace.h"

namespace vp {

// Without `recording` (its trace category is off) nothing is kept: the
// windows of a long run would otherwise grow with simulated time.
class WindowedActivity {
 public:
  WindowedActivity(uint64_t window_ps, bool recording)
      : window_ps_(window_ps), recording_(recording) {}

  // Activity over [start_ps, end_ps) moving `bytes`, spread evenly in time.
  void add(uint64_t start_ps, uint64_t end_ps, uint64_t bytes);

  // Emits, per window, "<name> bandwidth" (MB/s) and "<name> utilization"
  // (busy fraction) counters at the window's start; zero after idle gaps.
  void emit(Tracer& tracer, TraceCategory category, TraceTrack track, const std::string& name,
            uint64_t end_ps) const;

 private:
  struct Window {
    double busy_ps = 0;
    double bytes = 0;
  };
  uint64_t window_ps_;
  bool recording_;
  std::map<uint64_t, Window> windows_;
};

}  // namespace vp

namespace vp {

// A level (queue depth, outstanding count) averaged over fixed windows of
// simulated time: the integral of the level over each window / its length.
class WindowedLevel {
 public:
  WindowedLevel(uint64_t window_ps, bool recording)
      : window_ps_(window_ps), recording_(recording) {}
  // The level becomes `level` at `at_ps` (calls in non-decreasing time).
  void set(uint64_t at_ps, double level);
  // Emits "<name>" counters (series `series`) at each window's start.
  void emit(Tracer& tracer, TraceCategory category, TraceTrack track, const std::string& name,
            const char* series, uint64_t end_ps);

 private:
  void accumulate(uint64_t until_ps);
  uint64_t window_ps_;
  bool recording_;
  uint64_t last_ps_ = 0;
  double level_ = 0;
  std::map<uint64_t, double> area_;  // window -> integral of level over ps
};

}  // namespace vp
