#include "windowed.h"

#include <algorithm>

#include "clock.h"

namespace vp {

void WindowedActivity::add(uint64_t start_ps, uint64_t end_ps, uint64_t bytes) {
  if (!recording_ || end_ps <= start_ps) return;
  const double span = static_cast<double>(end_ps - start_ps);
  for (uint64_t w = start_ps / window_ps_; w * window_ps_ < end_ps; ++w) {
    const uint64_t lo = std::max(start_ps, w * window_ps_);
    const uint64_t hi = std::min(end_ps, (w + 1) * window_ps_);
    Window& win = windows_[w];
    const double part = static_cast<double>(hi - lo);
    win.busy_ps += part;
    win.bytes += static_cast<double>(bytes) * part / span;
  }
}

void WindowedActivity::emit(Tracer& tracer, TraceCategory category, TraceTrack track,
                            const std::string& name, uint64_t end_ps) const {
  if (!tracer.on(category)) return;
  const std::string bw = name + " bandwidth", util = name + " utilization";
  const double window_s = static_cast<double>(window_ps_) * 1e-12;
  bool have_previous = false;
  uint64_t previous = 0;
  auto zero_at = [&](uint64_t w) {
    tracer.counter(category, track, bw, ps_time(w * window_ps_), {{"MBps", 0.0}});
    tracer.counter(category, track, util, ps_time(w * window_ps_), {{"busy", 0.0}});
  };
  for (const auto& [w, win] : windows_) {
    if (have_previous && w != previous + 1) zero_at(previous + 1);
    const double mbps = win.bytes / window_s / 1e6;
    tracer.counter(category, track, bw, ps_time(w * window_ps_), {{"MBps", mbps}});
    tracer.counter(category, track, util, ps_time(w * window_ps_),
                   {{"busy", win.busy_ps / static_cast<double>(window_ps_)}});
    have_previous = true;
    previous = w;
  }
  if (have_previous && (previous + 1) * window_ps_ <= end_ps) zero_at(previous + 1);
}

}  // namespace vp

namespace vp {

void WindowedLevel::accumulate(uint64_t until_ps) {
  if (until_ps <= last_ps_) return;
  if (level_ != 0) {
    for (uint64_t w = last_ps_ / window_ps_; w * window_ps_ < until_ps; ++w) {
      const uint64_t lo = std::max(last_ps_, w * window_ps_);
      const uint64_t hi = std::min(until_ps, (w + 1) * window_ps_);
      area_[w] += level_ * static_cast<double>(hi - lo);
    }
  }
  last_ps_ = until_ps;
}

void WindowedLevel::set(uint64_t at_ps, double level) {
  if (!recording_) return;
  accumulate(at_ps);
  level_ = level;
}

void WindowedLevel::emit(Tracer& tracer, TraceCategory category, TraceTrack track,
                         const std::string& name, const char* series, uint64_t end_ps) {
  accumulate(end_ps);
  if (!tracer.on(category)) return;
  bool have_previous = false;
  uint64_t previous = 0;
  for (const auto& [w, area] : area_) {
    if (have_previous && w != previous + 1) {
      tracer.counter(category, track, name, ps_time((previous + 1) * window_ps_), {{series, 0.0}});
    }
    tracer.counter(category, track, name, ps_time(w * window_ps_),
                   {{series, area / static_cast<double>(window_ps_)}});
    have_previous = true;
    previous = w;
  }
  if (have_previous && (previous + 1) * window_ps_ <= end_ps) {
    tracer.counter(category, track, name, ps_time((previous + 1) * window_ps_), {{series, 0.0}});
  }
}

}  // namespace vp
