#include "trace.h"

#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "clock.h"
#include "vp/config/units.h"

namespace vp {

Tracer::Tracer() = default;

Tracer::~Tracer() {
  close();
}

namespace {
constexpr size_t kFlushBytes = 1 << 20;
constexpr size_t kQueuedBlocks = 4;
// Fast and already about 9x on a trace (level 6 gives 10x at twice the time).
constexpr int kGzipLevel = Z_BEST_SPEED;

void append_uint(std::string& out, uint64_t v) {
  char buf[24];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  out.append(buf, ptr);
}
// The shortest text that reads back exactly (format_real's), without a temporary.
void append_real(std::string& out, double v) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  out.append(buf, ptr);
}
}  // namespace

void Tracer::open(const std::string& path, uint32_t mask, Format format) {
  close();
  file_ = std::fopen(path.c_str(), "w");
  if (!file_)
    throw std::runtime_error(path + ": cannot create trace file: " + std::strerror(errno));
  format_ = format;
  if (format == Format::JsonGz) {
    zstream_ = std::make_unique<z_stream_s>();
    // windowBits 15 + 16: a gzip member, its header without a name or time
    // (the same run gives the same bytes).
    if (deflateInit2(zstream_.get(), kGzipLevel, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) !=
        Z_OK)
      throw std::runtime_error(path + ": cannot start the trace's compression");
    compressor_ = std::make_unique<BackgroundQueue<std::string>>(
        kQueuedBlocks, [this](std::string& block) { deflate_block(block, false); });
  }
  path_ = path;
  mask_ = mask;
  events_ = 0;
  out_.clear();
  out_.reserve(kFlushBytes + 4096);
  out_ +=
      "{\"displayTimeUnit\":\"ns\",\"otherData\":{\"timestamps\":\"simulated microseconds\"},\n"
      "\"traceEvents\":[\n";
}

void Tracer::flush() {
  if (format_ == Format::JsonGz) {
    compressor_->push(std::move(out_));
    out_ = std::string();
    out_.reserve(kFlushBytes + 4096);
    return;
  }
  if (!out_.empty() && std::fwrite(out_.data(), 1, out_.size(), file_) != out_.size())
    write_failed_ = true;
  out_.clear();
}

void Tracer::deflate_block(const std::string& block, bool last) {
  z_stream_s& z = *zstream_;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(block.data()));
  z.avail_in = static_cast<uInt>(block.size());
  compressed_.resize(1 << 18);
  int status = Z_OK;
  do {
    z.next_out = reinterpret_cast<Bytef*>(compressed_.data());
    z.avail_out = static_cast<uInt>(compressed_.size());
    status = deflate(&z, last ? Z_FINISH : Z_NO_FLUSH);
    const size_t produced = compressed_.size() - z.avail_out;
    if (status == Z_STREAM_ERROR ||
        (produced && std::fwrite(compressed_.data(), 1, produced, file_) != produced))
      write_failed_ = true;  // read by close() after the writer has joined
  } while (z.avail_out == 0 || (last && status == Z_OK));
}

void Tracer::close() {
  if (!file_) return;
  out_ += "\n]}\n";
  flush();
  if (format_ == Format::JsonGz) {
    compressor_.reset();  // every block compressed, the thread ended
    deflate_block(std::string(), true);
    deflateEnd(zstream_.get());
    zstream_.reset();
    format_ = Format::Json;
  }
  const bool failed = write_failed_ || std::ferror(file_) != 0;
  std::fclose(file_);
  file_ = nullptr;
  mask_ = 0;
  write_failed_ = false;
  if (failed) throw std::runtime_error(path_ + ": error writing the trace");
}

void Tracer::begin_event() {
  if (out_.size() >= kFlushBytes) flush();
  if (events_++ > 0) out_ += ",\n";
}

void Tracer::write_string(std::string_view s) {
  out_ += '"';
  // Names and categories rarely need escaping: the plain stretches in one go.
  size_t from = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c != '"' && c != '\\' && c >= 0x20) continue;
    out_.append(s.data() + from, i - from);
    from = i + 1;
    if (c == '"' || c == '\\') {
      out_ += '\\';
      out_ += s[i];
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out_ += buf;
    }
  }
  out_.append(s.data() + from, s.size() - from);
  out_ += '"';
}

void Tracer::write_time(const char* key, uint64_t ps) {
  // Microseconds with three decimals: nanosecond precision, exact text.
  const uint64_t ns = ps / 1000;
  out_ += ",\"";
  out_ += key;
  out_ += "\":";
  append_uint(out_, ns / 1000);
  const unsigned frac = static_cast<unsigned>(ns % 1000);
  out_ += '.';
  out_ += static_cast<char>('0' + frac / 100);
  out_ += static_cast<char>('0' + frac / 10 % 10);
  out_ += static_cast<char>('0' + frac % 10);
}

void Tracer::write_args(std::initializer_list<TraceArg> args) {
  if (args.size() == 0) return;
  out_ += ",\"args\":{";
  bool first = true;
  for (const TraceArg& a : args) {
    if (!first) out_ += ',';
    first = false;
    write_string(a.key);
    out_ += ':';
    switch (a.type) {
      case TraceArg::Type::Uint:
        append_uint(out_, a.u);
        break;
      case TraceArg::Type::Real:
        append_real(out_, a.d);
        break;
      case TraceArg::Type::Text:
        write_string(a.s);
        break;
    }
  }
  out_ += '}';
}

const char* Tracer::category_name(TraceCategory c) const {
  for (const auto& n : trace_category_names()) {
    if (n.category == c) return n.name;
  }
  return "?";
}

void Tracer::metadata(const char* what, int pid, int tid, std::string_view name, int sort_index) {
  const bool process = std::strcmp(what, "process_name") == 0;
  auto head = [&](const char* event) {
    begin_event();
    out_ += "{\"ph\":\"M\",\"name\":\"";
    out_ += event;
    out_ += "\",\"pid\":";
    append_uint(out_, static_cast<uint64_t>(pid));
    out_ += ",\"tid\":";
    append_uint(out_, static_cast<uint64_t>(tid));
  };
  head(what);
  out_ += ",\"args\":{\"name\":";
  write_string(name);
  out_ += "}}";
  head(process ? "process_sort_index" : "thread_sort_index");
  out_ += ",\"args\":{\"sort_index\":";
  append_uint(out_, static_cast<uint64_t>(sort_index));
  out_ += "}}";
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
  out_ += "{\"ph\":";
  out_ += phase;
  out_ += ",\"cat\":";
  write_string(category_name(c));
  out_ += ",\"name\":";
  write_string(name);
  out_ += ",\"pid\":";
  append_uint(out_, static_cast<uint64_t>(t.pid));
  if (on_thread) {  // counters belong to the process
    out_ += ",\"tid\":";
    append_uint(out_, static_cast<uint64_t>(t.tid));
  }
}

void Tracer::event_tail(std::initializer_list<TraceArg> args) {
  write_args(args);
  out_ += '}';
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
