// The trace API every component uses: Chrome trace-event JSON, which Perfetto
// UI (ui.perfetto.dev) and chrome://tracing open directly. A component asks
// for a track (process = component kind, thread = instance) and emits
// complete slices, instants and counters on it. Timestamps are simulated
// microseconds printed with nanosecond precision. When a category is off,
// `on()` is one AND and nothing is formatted.
#pragma once

#include <cstdio>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <systemc>
#include <vector>

#include "background_queue.h"
#include "trace_categories.h"

struct z_stream_s;

namespace vp {

struct TraceTrack {
  int pid = 0;
  int tid = 0;
};

// One key/value in an event's "args".
struct TraceArg {
  enum class Type { Uint, Real, Text };
  TraceArg(const char* k, uint64_t v) : key(k), type(Type::Uint), u(v) {}
  TraceArg(const char* k, int v) : key(k), type(Type::Uint), u(static_cast<uint64_t>(v)) {}
  TraceArg(const char* k, double v) : key(k), type(Type::Real), d(v) {}
  TraceArg(const char* k, std::string_view v) : key(k), type(Type::Text), s(v) {}
  TraceArg(const char* k, const char* v) : key(k), type(Type::Text), s(v) {}
  const char* key;
  Type type;
  uint64_t u = 0;
  double d = 0;
  std::string_view s;
};

class Tracer {
 public:
  Tracer();
  ~Tracer();
  Tracer(const Tracer&) = delete;
  Tracer& operator=(const Tracer&) = delete;

  // How the file is written: JSON as it is, or gzip-compressed (Perfetto UI
  // and slamvp-trace read both; about 9x smaller) by a host thread of its
  // own, so compressing costs the simulation nothing on a second core.
  enum class Format { Json, JsonGz };

  // Starts writing `path` recording the categories in `mask`. Throws
  // std::runtime_error naming the file if it cannot be created.
  void open(const std::string& path, uint32_t mask, Format format = Format::Json);
  // Terminates the JSON document; safe to call twice.
  void close();

  bool on(TraceCategory c) const { return (mask_ & static_cast<uint32_t>(c)) != 0; }

  // The track for (process, thread), created on first use with its name
  // metadata; tracks are numbered in order of creation (deterministic).
  TraceTrack track(const std::string& process, const std::string& thread);

  void complete(TraceCategory c, TraceTrack t, std::string_view name, const sc_core::sc_time& start,
                const sc_core::sc_time& end, std::initializer_list<TraceArg> args = {});
  void instant(TraceCategory c, TraceTrack t, std::string_view name, const sc_core::sc_time& at,
               std::initializer_list<TraceArg> args = {});
  // A counter track named `name` in the track's process; each arg is a series.
  void counter(TraceCategory c, TraceTrack t, std::string_view name, const sc_core::sc_time& at,
               std::initializer_list<TraceArg> series);

 private:
  void begin_event();
  void event_head(const char* phase, TraceCategory c, std::string_view name, TraceTrack t,
                  bool on_thread);
  void event_tail(std::initializer_list<TraceArg> args);
  void write_string(std::string_view s);
  void write_args(std::initializer_list<TraceArg> args);
  void write_time(const char* key, uint64_t ps);
  void metadata(const char* what, int pid, int tid, std::string_view name, int sort_index);
  const char* category_name(TraceCategory c) const;

  void flush();
  void deflate_block(const std::string& block, bool last);  // on the writer's thread

  std::FILE* file_ = nullptr;
  Format format_ = Format::Json;
  // Format::JsonGz: out_'s blocks compressed and written by a host thread,
  // at most kQueuedBlocks behind (memory stays flat when it falls behind).
  std::unique_ptr<z_stream_s> zstream_;
  std::unique_ptr<BackgroundQueue<std::string>> compressor_;
  std::string compressed_;
  std::string out_;  // events are formatted here and written in large blocks
  bool write_failed_ = false;
  std::string path_;
  uint32_t mask_ = 0;
  uint64_t events_ = 0;
  std::map<std::string, int> pids_;
  std::map<std::pair<int, std::string>, int> tids_;
  std::map<int, int> next_tid_;
};

}  // namespace vp
