#include "trace.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "clock.h"
#include "vp/config/units.h"

namespace vp {

Tracer::~Tracer() {
  close();
}

void Tracer::open(const std::string& path, uint32_t mask) {
  close();
  file_ = std::fopen(path.c_str(), "w");
  if (!file_)
    throw std::runtime_error(path + ": cannot create trace file: " + std::strerror(errno));
  path_ = path;
  mask_ = mask;
  events_ = 0;
  std::fputs(
      "{\"displayTimeUnit\":\"ns\",\"otherData\":{\"timestamps\":\"simulated microseconds\"},\n"
      "\"traceEvents\":[\n",
      file_);
}

void Tracer::close() {
  if (!file_) return;
  std::fputs("\n]}\n", file_);
  const bool failed = std::ferror(file_) != 0;
  std::fclose(file_);
  file_ = nullptr;
  mask_ = 0;
  if (failed) throw std::runtime_error(path_ + ": error writing the trace");
}

void Tracer::begin_event() {
  if (events_++ > 0) std::fputs(",\n", file_);
}

void Tracer::write_string(std::string_view s) {
  std::fputc('"', file_);
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      std::fputc('\\', file_);
      std::fputc(ch, file_);
    } else if (c < 0x20) {
      std::fprintf(file_, "\\u%04x", c);
    } else {
      std::fputc(ch, file_);
    }
  }
  std::fputc('"', file_);
}

void Tracer::write_time(const char* key, uint64_t ps) {
  // Microseconds with three decimals: nanosecond precision, exact text.
  const uint64_t ns = ps / 1000;
  std::fprintf(file_, ",\"%s\":%llu.%03llu", key, static_cast<unsigned long long>(ns / 1000),
               static_cast<unsigned long long>(ns % 1000));
}

void Tracer::write_args(std::initializer_list<TraceArg> args) {
  if (args.size() == 0) return;
  std::fputs(",\"args\":{", file_);
  bool first = true;
  for (const TraceArg& a : args) {
    if (!first) std::fputc(',', file_);
    first = false;
    write_string(a.key);
    std::fputc(':', file_);
    switch (a.type) {
      case TraceArg::Type::Uint:
        std::fprintf(file_, "%llu", static_cast<unsigned long long>(a.u));
        break;
      case TraceArg::Type::Real:
        std::fputs(format_real(a.d).c_str(), file_);
        break;
      case TraceArg::Type::Text:
        write_string(a.s);
        break;
    }
  }
  std::fputc('}', file_);
}

const char* Tracer::category_name(TraceCategory c) const {
  for (const auto& n : trace_category_names()) {
    if (n.category == c) return n.name;
  }
  return "?";
}

void Tracer::metadata(const char* what, int pid, int tid, std::string_view name, int sort_index) {
  begin_event();
  std::fprintf(file_,
               "{\"ph\":\"M\",\"name\":\"%s\",\"pid\":%d,\"tid\":%d,\"args\":{\"name\":", what, pid,
               tid);
  write_string(name);
  std::fputs("}}", file_);
  begin_event();
  const bool process = std::strcmp(what, "process_name") == 0;
  std::fprintf(file_,
               "{\"ph\":\"M\",\"name\":\"%s\",\"pid\":%d,\"tid\":%d,\"args\":{\"sort_index\":%d}}",
               process ? "process_sort_index" : "thread_sort_index", pid, tid, sort_index);
}

TraceTrack Tracer::track(const std::string& process, const std::string& thread) {
  TraceTrack t;
  auto pit = pids_.find(process);
  if (pit == pids_.end()) {
    const int pid = static_cast<int>(pids_.size()) + 1;
    pit = pids_.emplace(process, pid).first;
    if (file_) metadata("process_name", pid, 0, process, pid);
  }
  t.pid = pit->second;
  auto key = std::make_pair(t.pid, thread);
  auto tit = tids_.find(key);
  if (tit == tids_.end()) {
    const int tid = ++next_tid_[t.pid];
    tit = tids_.emplace(key, tid).first;
    if (file_) metadata("thread_name", t.pid, tid, thread, tid);
  }
  t.tid = tit->second;
  return t;
}

void Tracer::event_head(const char* phase, TraceCategory c, std::string_view name, TraceTrack t,
                        bool on_thread) {
  begin_event();
  std::fprintf(file_, "{\"ph\":%s,\"cat\":", phase);
  write_string(category_name(c));
  std::fputs(",\"name\":", file_);
  write_string(name);
  if (on_thread)
    std::fprintf(file_, ",\"pid\":%d,\"tid\":%d", t.pid, t.tid);
  else
    std::fprintf(file_, ",\"pid\":%d", t.pid);  // counters belong to the process
}

void Tracer::event_tail(std::initializer_list<TraceArg> args) {
  write_args(args);
  std::fputc('}', file_);
}

void Tracer::complete(TraceCategory c, TraceTrack t, std::string_view name,
                      const sc_core::sc_time& start, const sc_core::sc_time& end,
                      std::initializer_list<TraceArg> args) {
  if (!on(c) || !file_) return;
  event_head("\"X\"", c, name, t, true);
  // Duration from the truncated endpoints, so the slice ends exactly where printed.
  const uint64_t start_ns = to_ps(start) / 1000, end_ns = to_ps(end) / 1000;
  write_time("ts", start_ns * 1000);
  write_time("dur", (end_ns - start_ns) * 1000);
  event_tail(args);
}

void Tracer::instant(TraceCategory c, TraceTrack t, std::string_view name,
                     const sc_core::sc_time& at, std::initializer_list<TraceArg> args) {
  if (!on(c) || !file_) return;
  event_head("\"i\",\"s\":\"t\"", c, name, t, true);
  write_time("ts", to_ps(at));
  event_tail(args);
}

void Tracer::counter(TraceCategory c, TraceTrack t, std::string_view name,
                     const sc_core::sc_time& at, std::initializer_list<TraceArg> series) {
  if (!on(c) || !file_) return;
  event_head("\"C\"", c, name, t, false);
  write_time("ts", to_ps(at));
  event_tail(series);
}

}  // namespace vp
