// Waveforms of the platform's state in Value Change Dump format (IEEE
// 1364-2005 §18), `waves.vcd`, for GTKWave: interrupt lines, the GIC's
// pending and active bits, the camera's frame/line valid, DMA channels'
// and IPs' busy/done, the bus ports' outstanding counts.
//
// Components declare signals while the platform is built (`signal()`
// returns nullptr for one the scenario's run.vcd patterns do not select, so
// an unselected signal costs one branch) and report each change with the
// simulated time it happens at. Not the kernel's sc_trace: most of this
// state is not in sc_signals, the kernel samples every traced variable at
// the end of every time step, and changes happen at times the reporter
// knows but SystemC has not reached yet (the CPU's local time in its
// quantum, a line's end). Changes are held in time order and written once
// SystemC time has passed them (nothing is reported in the past), a value
// equal to the last written one is not written again, and several changes
// of one signal at one time leave the last.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

namespace vp {

class Waves;

class WaveSignal {
 public:
  // The value from `at` on (at >= SystemC's time now).
  void set(const sc_core::sc_time& at, uint64_t value);
  void set(uint64_t value) { set(sc_core::sc_time_stamp(), value); }
  const std::string& name() const { return name_; }
  unsigned width() const { return width_; }

 private:
  friend class Waves;
  WaveSignal(Waves& waves, std::string name, unsigned width, uint64_t initial, std::string id)
      : waves_(waves), name_(std::move(name)), width_(width), value_(initial), id_(std::move(id)) {}
  Waves& waves_;
  std::string name_;
  unsigned width_;
  uint64_t value_;  // last written
  std::string id_;
};

class Waves {
 public:
  Waves() = default;  // disabled: every signal() is nullptr
  ~Waves();
  Waves(const Waves&) = delete;
  Waves& operator=(const Waves&) = delete;

  // Selects signals whose dotted name matches one of `patterns` (shell
  // globs: `gic.*`, `*.busy`, `*`) and writes them to `path` when the first
  // change is reported (or at close()).
  void open(const std::string& path, std::vector<std::string> patterns);
  bool enabled() const { return !patterns_.empty(); }

  // Declares `name` ("gic.irq7.pending": scopes, then the variable), `width`
  // bits, its value at time 0. nullptr if not selected. Declaring after the
  // first change, or twice, is a programming error (throws).
  WaveSignal* signal(const std::string& name, unsigned width, uint64_t initial = 0);

  // The patterns that selected nothing (the platform reports them as a scenario error).
  std::vector<std::string> unmatched_patterns() const;
  // Every name declared so far, selected or not (for that error's message).
  const std::vector<std::string>& declared() const { return declared_; }

  // Writes what is left (every pending change) and closes the file.
  void close();

 private:
  friend class WaveSignal;
  struct Change {
    WaveSignal* signal;
    uint64_t value;
  };
  void change(WaveSignal& s, const sc_core::sc_time& at, uint64_t value);
  void write_header();
  void flush_before(uint64_t ps);  // writes every change earlier than `ps`
  void write_value(const WaveSignal& s, uint64_t value);

  std::string path_;
  std::vector<std::string> patterns_;
  std::vector<bool> pattern_used_;
  std::vector<std::string> declared_;
  std::vector<std::unique_ptr<WaveSignal>> signals_;
  std::ofstream out_;
  bool header_written_ = false;
  bool closed_ = false;
  // Pending changes by time (ps); within one time, in the order reported.
  std::map<uint64_t, std::vector<Change>> pending_;
  uint64_t written_time_ = 0;  // the last #time written
};

}  // namespace vp
