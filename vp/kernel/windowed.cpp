#include "windowed.h"

#include <algorithm>
#include <stdexcept>

#include "clock.h"

namespace vp {

namespace {
uint64_t now_ps() {
  return static_cast<uint64_t>(sc_core::sc_time_stamp().value());
}
}  // namespace

void WindowedActivity::attach(Tracer& tracer, TraceCategory category, TraceTrack track,
                              std::string name) {
  bandwidth_name_ = name + " bandwidth";
  utilization_name_ = name + " utilization";
  target_ = {&tracer, category, track, std::move(name)};
}

void WindowedActivity::add(uint64_t start_ps, uint64_t end_ps, uint64_t bytes) {
  if (!recording_ || end_ps <= start_ps) return;
  if (start_ps / window_ps_ < written_below_) {
    throw std::logic_error("counter '" + target_.name + "': activity at " +
                           std::to_string(start_ps) + " ps, in a window already written");
  }
  const double span = static_cast<double>(end_ps - start_ps);
  for (uint64_t w = start_ps / window_ps_; w * window_ps_ < end_ps; ++w) {
    const uint64_t lo = std::max(start_ps, w * window_ps_);
    const uint64_t hi = std::min(end_ps, (w + 1) * window_ps_);
    Window& win = windows_[w];
    const double part = static_cast<double>(hi - lo);
    win.busy_ps += part;
    win.bytes += static_cast<double>(bytes) * part / span;
  }
  // Intervals start in the present or later (at most a clock edge
  // before it): windows that ended two windows ago are final.
  if (target_.tracer) {
    const uint64_t now_window = now_ps() / window_ps_;
    if (now_window > 2) write_before(now_window - 2);
  }
}

void WindowedActivity::write_zero(uint64_t w) {
  Tracer& t = *target_.tracer;
  t.counter(target_.category, target_.track, bandwidth_name_, ps_time(w * window_ps_),
            {{"MBps", 0.0}});
  t.counter(target_.category, target_.track, utilization_name_, ps_time(w * window_ps_),
            {{"busy", 0.0}});
}

void WindowedActivity::write_before(uint64_t below) {
  if (below <= written_below_) return;
  written_below_ = below;
  Tracer& t = *target_.tracer;
  const double window_s = static_cast<double>(window_ps_) * 1e-12;
  while (!windows_.empty() && windows_.begin()->first < below) {
    const auto [w, win] = *windows_.begin();
    windows_.erase(windows_.begin());
    if (!t.on(target_.category)) continue;
    if (have_previous_ && w != previous_ + 1) write_zero(previous_ + 1);
    t.counter(target_.category, target_.track, bandwidth_name_, ps_time(w * window_ps_),
              {{"MBps", win.bytes / window_s / 1e6}});
    t.counter(target_.category, target_.track, utilization_name_, ps_time(w * window_ps_),
              {{"busy", win.busy_ps / static_cast<double>(window_ps_)}});
    have_previous_ = true;
    previous_ = w;
  }
}

void WindowedActivity::emit(uint64_t end_ps) {
  if (!target_.tracer) return;
  write_before(UINT64_MAX);
  if (target_.tracer->on(target_.category) && have_previous_ &&
      (previous_ + 1) * window_ps_ <= end_ps)
    write_zero(previous_ + 1);
}

void WindowedLevel::attach(Tracer& tracer, TraceCategory category, TraceTrack track,
                           std::string name, const char* series) {
  target_ = {&tracer, category, track, std::move(name)};
  series_ = series;
}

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
  // Later changes only add to the window of at_ps and after.
  if (target_.tracer) write_before(at_ps / window_ps_);
}

void WindowedLevel::write_before(uint64_t below) {
  Tracer& t = *target_.tracer;
  while (!area_.empty() && area_.begin()->first < below) {
    const auto [w, area] = *area_.begin();
    area_.erase(area_.begin());
    if (!t.on(target_.category)) continue;
    if (have_previous_ && w != previous_ + 1) {
      t.counter(target_.category, target_.track, target_.name,
                ps_time((previous_ + 1) * window_ps_), {{series_, 0.0}});
    }
    t.counter(target_.category, target_.track, target_.name, ps_time(w * window_ps_),
              {{series_, area / static_cast<double>(window_ps_)}});
    have_previous_ = true;
    previous_ = w;
  }
}

void WindowedLevel::emit(uint64_t end_ps) {
  accumulate(end_ps);
  if (!target_.tracer) return;
  write_before(UINT64_MAX);
  if (target_.tracer->on(target_.category) && have_previous_ &&
      (previous_ + 1) * window_ps_ <= end_ps) {
    target_.tracer->counter(target_.category, target_.track, target_.name,
                            ps_time((previous_ + 1) * window_ps_), {{series_, 0.0}});
  }
}

}  // namespace vp
