#include "frame_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vp/kernel/clock.h"
#include "vp/kernel/stats.h"

namespace vp {

namespace {
std::string ns_text(uint64_t ps) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%llu.%03llu", static_cast<unsigned long long>(ps / 1000),
                static_cast<unsigned long long>(ps % 1000));
  return buf;
}
}  // namespace

FrameTable::FrameTable(Tracer& tracer)
    : tracer_(tracer), track_(tracer.track("frames", "pipeline")) {}

int FrameTable::add_time_column(const std::string& name, bool required_for_done) {
  columns_.push_back(Column{name, required_for_done});
  for (auto& [frame, r] : rows_) r.times_ps.resize(columns_.size());
  return static_cast<int>(columns_.size()) - 1;
}

int FrameTable::add_count_column(const std::string& name) {
  const int index = add_time_column(name, false);
  columns_.back().count = true;
  return index;
}

bool FrameTable::is_set(uint64_t frame, int column) const {
  const auto it = rows_.find(frame);
  return it != rows_.end() && static_cast<size_t>(column) < it->second.times_ps.size() &&
         it->second.times_ps[static_cast<size_t>(column)].has_value();
}

std::optional<uint64_t> FrameTable::since_start_ps(uint64_t frame, int column) const {
  if (!is_set(frame, column) || !has_started(frame)) return std::nullopt;
  const Row& r = rows_.at(frame);
  return *r.times_ps[static_cast<size_t>(column)] - *r.start_ps;
}

bool FrameTable::has_started(uint64_t frame) const {
  const auto it = rows_.find(frame);
  return it != rows_.end() && it->second.start_ps.has_value();
}

void FrameTable::skip(uint64_t frame) {
  Row& r = row(frame);
  if (r.skipped || r.done_ps) return;
  r.skipped = true;
  ++skipped_count_;
}

void FrameTable::set_count(uint64_t frame, int column, uint64_t value) {
  row(frame).times_ps.at(static_cast<size_t>(column)) = value;
}

FrameTable::Row& FrameTable::row(uint64_t frame) {
  Row& r = rows_[frame];
  r.times_ps.resize(columns_.size());
  return r;
}

void FrameTable::start(uint64_t frame, const sc_core::sc_time& t) {
  Row& r = row(frame);
  r.start_ps = to_ps(t);
  check_done(frame, r);
}

void FrameTable::set_time(uint64_t frame, int column, const sc_core::sc_time& t) {
  Row& r = row(frame);
  r.times_ps.at(static_cast<size_t>(column)) = to_ps(t);
  check_done(frame, r);
}

void FrameTable::check_done(uint64_t frame, Row& r) {
  if (r.done_ps || r.skipped || !r.start_ps) return;
  uint64_t done = *r.start_ps;
  for (size_t c = 0; c < columns_.size(); ++c) {
    if (!columns_[c].required) continue;
    if (!r.times_ps[c]) return;
    done = std::max(done, *r.times_ps[c]);
  }
  r.done_ps = done;
  ++done_count_;
  tracer_.complete(TraceCategory::Frames, track_, "frame " + std::to_string(frame),
                   ps_time(*r.start_ps), ps_time(done), {{"frame", frame}});
  if (on_done) on_done(frame, ps_time(done));
}

std::string FrameTable::csv() const {
  std::string out = "frame,t_start_ns";
  for (const Column& c : columns_) out += "," + c.name;
  out += ",t_done_ns,latency_ns\n";
  for (const auto& [frame, r] : rows_) {
    out += std::to_string(frame) + "," + (r.start_ps ? ns_text(*r.start_ps) : "");
    for (size_t c = 0; c < r.times_ps.size(); ++c) {
      const auto& v = r.times_ps[c];
      out += "," + (!v ? std::string() : columns_[c].count ? std::to_string(*v) : ns_text(*v));
    }
    out += "," + (r.done_ps ? ns_text(*r.done_ps) : "");
    out += "," + (r.done_ps ? ns_text(*r.done_ps - *r.start_ps) : "");
    out += "\n";
  }
  return out;
}

nlohmann::json FrameTable::summary() const {
  ExactHistogram latency;  // a sample per frame: exact
  std::optional<uint64_t> first_done, last_done;
  for (const auto& [frame, r] : rows_) {
    if (!r.done_ps) continue;
    latency.add(*r.done_ps - *r.start_ps);
    if (!first_done || *r.done_ps < *first_done) first_done = r.done_ps;
    if (!last_done || *r.done_ps > *last_done) last_done = r.done_ps;
  }
  nlohmann::json j;
  j["count"] = done_count_;
  j["started"] = rows_.size();
  j["skipped"] = skipped_count_;
  if (done_count_ >= 2 && *last_done > *first_done) {
    j["fps"] = static_cast<double>(done_count_ - 1) /
               (static_cast<double>(*last_done - *first_done) * 1e-12);
  } else {
    j["fps"] = nullptr;
  }
  nlohmann::json lat;
  if (latency.count() == 0) {
    for (const char* k : {"mean", "p50", "p99", "max"}) lat[k] = nullptr;
  } else {
    lat["mean"] = latency.mean() * 1e-9;
    lat["p50"] = static_cast<double>(latency.percentile(50)) * 1e-9;
    lat["p99"] = static_cast<double>(latency.percentile(99)) * 1e-9;
    lat["max"] = static_cast<double>(latency.max()) * 1e-9;
  }
  j["latency_ms"] = lat;
  // The period between consecutive done frames (in done order).
  std::vector<uint64_t> done_times;
  for (const auto& [frame, r] : rows_)
    if (r.done_ps) done_times.push_back(*r.done_ps);
  std::sort(done_times.begin(), done_times.end());
  nlohmann::json period;
  if (done_times.size() < 2) {
    for (const char* k : {"mean", "std", "p99"}) period[k] = nullptr;
  } else {
    ExactHistogram periods;
    double sum = 0, sum2 = 0;
    for (size_t i = 1; i < done_times.size(); ++i) {
      const uint64_t p = done_times[i] - done_times[i - 1];
      periods.add(p);
      sum += static_cast<double>(p);
      sum2 += static_cast<double>(p) * static_cast<double>(p);
    }
    const double n = static_cast<double>(done_times.size() - 1), mean = sum / n;
    period["mean"] = mean * 1e-9;
    period["std"] = std::sqrt(std::max(0.0, sum2 / n - mean * mean)) * 1e-9;
    period["p99"] = static_cast<double>(periods.percentile(99)) * 1e-9;
  }
  j["period_ms"] = period;
  return j;
}

}  // namespace vp
