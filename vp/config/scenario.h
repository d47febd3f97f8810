// The scenario: every parameter of a run, as typed structs. The member
// initialisers below are THE defaults (one place); `bind()` in scenario.cpp
// declares each key's name, range and meaning once.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "units.h"

namespace vp::config {
class Binder;
}

namespace vp {

struct TraceConfig {
  std::vector<std::string> categories{"all"};
  Duration counter_window = Duration::from_us(10);
};

struct RunConfig {
  uint64_t frames = 10;
  Duration sim_time{0};
  uint64_t seed = 1;
  TraceConfig trace;
};

struct MemoryPreload {
  std::string file;
  uint64_t address = 0;
};

// DDR timing defaults are those of a DDR3-1066 7-7-7 part (tCK 1.875 ns) on the
// Zynq-7020's 32-bit interface; see vp/mem/README.md for their derivation.
struct DdrConfig {
  std::string model = "fixed_latency";
  uint64_t base = 0x00000000;
  ByteSize size{512ull << 20};
  Frequency clock{533333333};
  uint64_t width_bits = 32;
  uint64_t transfers_per_clock = 2;
  uint64_t read_latency_cycles = 14;   // tRCD + CL = 7 + 7
  uint64_t write_latency_cycles = 13;  // tRCD + CWL = 7 + 6
  std::vector<MemoryPreload> preload;
};

struct PlatformConfig {
  DdrConfig ddr;
};

// Video timing of the camera. Defaults: VGA 640x480 in an 800x525 total at
// 25.175 MHz (the VESA 640x480@60 timing).
struct CameraConfig {
  uint64_t width = 640;
  uint64_t height = 480;
  uint64_t h_total = 800;
  uint64_t v_total = 525;
  Frequency pixel_clock{25175000};
  double fps = 0.0;  // 0: free-running at pixel_clock / (h_total * v_total)
  Duration start{0};
};

struct TrafficConfig {
  std::string name;
  double read_fraction = 1.0;
  std::string pattern = "sequential";
  uint64_t base = 0x10000000;
  ByteSize size{1ull << 20};
  ByteSize stride{0};
  ByteSize burst_bytes{64};
  double bandwidth_MBps = 0.0;  // 0: back-to-back
  Duration start{0};
  Duration stop{0};  // 0: until the end of the run
};

// Where each key of a loaded scenario came from: "file:line:col" for keys in
// the file, "--set k=v" for overrides. Keys left at their default are absent.
class SourceMap {
 public:
  void set(const std::string& path, const std::string& location) { where_[path] = location; }
  // The most specific known origin of `path` (falls back to its parents, then
  // to the scenario file itself).
  std::string where(const std::string& path) const;
  void set_file(std::string file) { file_ = std::move(file); }

 private:
  std::string file_;
  std::map<std::string, std::string> where_;
};

struct Scenario {
  std::string name;  // the scenario file's stem
  std::string file;  // the scenario file as given
  PlatformConfig platform;
  CameraConfig camera;
  std::vector<TrafficConfig> traffic;
  RunConfig run;
  SourceMap source;
};

namespace config {
void bind(Binder& b, TraceConfig& c);
void bind(Binder& b, RunConfig& c);
void bind(Binder& b, MemoryPreload& c);
void bind(Binder& b, DdrConfig& c);
void bind(Binder& b, PlatformConfig& c);
void bind(Binder& b, CameraConfig& c);
void bind(Binder& b, TrafficConfig& c);
void bind(Binder& b, Scenario& c);
}  // namespace config

}  // namespace vp
