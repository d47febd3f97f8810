// The scenario: every parameter of a run, as typed structs. The member
// initialisers below are THE defaults (one place); `bind()` in scenario.cpp
// declares each key's name, range and meaning once.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "units.h"
#include "vp/mem/ddr3_timing.h"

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
  bool protocol_checks = true;  // a ProtocolChecker on every socket pair of the bus
  bool dump_features = false;   // features/frame_NNNNNN.csv: the lists the firmware reports
  bool dump_tracks = false;     // tracks.csv: the tracks the firmware reports
  TraceConfig trace;
};

struct MemoryPreload {
  std::string file;
  uint64_t address = 0;
};

// A port of the DDR controller, with its own request queue. Zynq-7020: port
// 0 serves the CPU (L2), 1 the HP0/HP1 pair, 2 the HP2/HP3 pair, 3 the
// central interconnect (GP ports, DMA).
struct DdrPortConfig {
  std::string name;
  uint64_t queue_depth = 8;
  uint64_t priority = 0;  // fixed_priority: higher wins
};

// DDR timing defaults are those of a DDR3-1066 7-7-7 part (tCK 1.875 ns) on the
// Zynq-7020's 32-bit interface; see vp/mem/README.md for their derivation.
struct DdrConfig {
  std::string model = "ddr3";
  uint64_t base = 0x00000000;
  ByteSize size{512ull << 20};
  Frequency clock{533333333};
  uint64_t width_bits = 32;
  uint64_t transfers_per_clock = 2;
  // fixed_latency model
  uint64_t read_latency_cycles = 14;   // tRCD + CL = 7 + 7
  uint64_t write_latency_cycles = 13;  // tRCD + CWL = 7 + 6
  // ddr3 model
  Ddr3Params timing;
  std::vector<DdrPortConfig> ports{{"cpu", 8, 0}, {"hp01", 8, 0}, {"hp23", 8, 0}, {"other", 8, 0}};
  std::string port_arbitration = "round_robin";
  std::string scheduler = "fr_fcfs";
  bool qos_first = true;  // the scheduler serves higher AxQOS first, then its policy
  uint64_t queue_depth = 16;
  std::vector<MemoryPreload> preload;
};

// A port of the AXI interconnect where one master attaches. Zynq-7020
// defaults: HP0-HP3 are 64-bit at 150 MHz into DDR ports hp01 / hp23; GP0
// is 32-bit at 100 MHz through the central interconnect (DDR port other);
// cpu is the L2 cache's 64-bit master at CPU_2x (333 MHz) into DDR port cpu.
struct BusPortConfig {
  std::string name;
  Frequency clock{150000000};
  uint64_t width_bits = 64;
  std::string ddr_port = "hp01";
  uint64_t read_outstanding = 8;
  uint64_t write_outstanding = 8;
  uint64_t request_latency_cycles = 1;   // one register slice towards the DDR
  uint64_t response_latency_cycles = 1;  // one register slice back
  uint64_t priority = 0;                 // fixed_priority: higher wins
};

struct BusConfig {
  // The switch in front of the DDR ports runs in Zynq's DDR_2x domain: 2/3
  // of DDR_3x (533.333 MHz) for DDR3-1066.
  Frequency clock{355555555};
  std::string arbitration = "round_robin";
  uint64_t max_burst_beats = 16;  // AXI3
  std::vector<BusPortConfig> ports{
      {"hp0", Frequency{150000000}, 64, "hp01", 8, 8, 1, 1, 0},
      {"hp1", Frequency{150000000}, 64, "hp01", 8, 8, 1, 1, 0},
      {"hp2", Frequency{150000000}, 64, "hp23", 8, 8, 1, 1, 0},
      {"hp3", Frequency{150000000}, 64, "hp23", 8, 8, 1, 1, 0},
      {"gp0", Frequency{100000000}, 32, "other", 8, 8, 1, 1, 0},
      {"cpu", Frequency{333333333}, 64, "cpu", 8, 8, 1, 1, 0},
  };
};

// The Cortex-A9 (an instruction-set simulator), present when a firmware is set.
// The CPU's cache model (cpu.memory_model: cache). Defaults: the Zynq's
// PL310 L2 controller, 512 KiB, 8 ways, 32-byte lines.
struct CacheConfig {
  ByteSize size{512 * 1024};
  uint64_t ways = 8;
  ByteSize line{32};
};

struct CpuConfig {
  Frequency clock{666666687};  // Zynq-7020 -1: 666.67 MHz
  double cpi = 1.0;            // cycles per instruction (the A9 issues up to two)
  uint64_t quantum_instructions = 10000;
  std::string memory_model = "dmi";
  CacheConfig cache;
};

// The AXI VDMA's write channel (S2MM): camera stream -> frame buffers in DDR.
struct VdmaConfig {
  bool enabled = false;
  std::string port = "hp0";       // the bus port its AXI master drives
  ByteSize line_buffer{4096};     // stream FIFO (C_S2MM_LINEBUFFER_DEPTH 512 x 64 bit)
  uint64_t max_burst_beats = 16;  // C_S2MM_MAX_BURST_LENGTH
  uint64_t outstanding = 8;       // writes in flight at most
};

// The AXI DMA: MM2S and S2MM channels, their streams looped back until IPs use them.
struct DmaConfig {
  bool enabled = false;
  std::string port = "hp2";    // the bus port its AXI master drives
  Frequency clock{100000000};  // FCLK_CLK0: the stream and its timers
  uint64_t stream_bytes = 4;   // AXI4-Stream tdata width (32 bits)
  uint64_t max_burst_beats = 16;
  uint64_t outstanding = 4;
  ByteSize loopback_fifo{4096};  // MM2S -> S2MM stream FIFO
  bool scatter_gather = true;    // C_INCLUDE_SG: descriptors; false: simple mode
};

// The FAST + BRIEF extractor IP (ip/fast_brief): the reset values of its
// registers (threshold, nms, max_features) and its hardware parameters. It
// takes the camera's stream and sends its feature records into the AXI DMA's
// S2MM channel.
struct FastBriefConfig {
  bool enabled = false;
  uint64_t threshold = 20;
  bool nms = true;
  uint64_t max_features = 1000;
  uint64_t pipeline_latency = 12;  // pixel clocks from the decision pixel to the record
  ByteSize fifo{2048};             // output FIFO: 512 x 32-bit, one BRAM18
};

// The BRIEF correlator IP (ip/correlator): N cores on the camera's stream.
struct CorrelatorConfig {
  bool enabled = false;
  uint64_t n = 20;                // correlator cores
  std::string popcount = "lut6";  // adder_tree | lut6 | bram: pipeline depth and fmax
  bool scheduler = false;         // a core serves several windows that share no row
  bool allow_overclock = false;   // a pixel clock above fmax: a warning, not an error
};

struct IpsConfig {
  FastBriefConfig fast_brief;
  CorrelatorConfig correlator;
};

struct PlatformConfig {
  CpuConfig cpu;
  BusConfig bus;
  DdrConfig ddr;
  VdmaConfig vdma;
  DmaConfig dma;
};

struct SoftwareConfig {
  std::string
      firmware;  // an app name from sw/apps (build/firmware/NAME.elf) or an ELF path; empty: no CPU
  std::vector<std::string>
      dump_symbols;  // firmware data objects written to DIR/symbols/NAME.bin at the end
  // Where each stage of the vision pipeline runs: hw (its IP) or sw (the CPU).
  struct Mapping {
    std::string extract = "hw";
    std::string correlate = "hw";
  } mapping;
  // The feature tracker (sw/apps/track).
  struct Track {
    uint64_t max_tracks = 20;
    bool drop_late_frames = true;  // behind the camera: take the newest frame, count the skipped
    uint64_t window = 12;          // search window half-size, px (grows with each miss)
    uint64_t max_distance = 20;    // a match: Hamming distance at most this (of 128)
    uint64_t max_misses = 3;       // a track missed more often in a row is dropped
    uint64_t min_separation = 16;  // new tracks start this far (px) from the others
  } track;
};

// Video timing of the camera. Defaults: VGA 640x480 in an 800x525 total at
// 25.175 MHz (the VESA 640x480@60 timing).
// Where the camera's images come from. `synthetic` renders a textured 3-D
// room along a trajectory (ground truth exact); the others read data on disk.
struct CameraSourceConfig {
  std::string kind = "synthetic";     // synthetic | folder | tum | euroc | kitti
  std::string path;                   // folder / data-set root (not for synthetic)
  std::string size_policy = "error";  // image size != camera size: error | resize | crop
  // synthetic
  std::string scene = "room";         // room | room_box (a textured box on the floor)
  std::string trajectory = "circle";  // circle | line | shake | rotation
  double fov_deg = 60.0;              // horizontal field of view of the pinhole camera
  double speed_mps = 0.5;             // along the trajectory (rotation: rad/s = speed / 1 m)
  double noise_sigma = 0.0;           // grey levels, Gaussian, seeded
  double blur_sigma = 0.0;            // pixels, Gaussian
};

struct CameraConfig {
  uint64_t width = 640;
  uint64_t height = 480;
  uint64_t h_total = 800;
  uint64_t v_total = 525;
  Frequency pclk_hz{25175000};
  double fps = 0.0;  // 0: free-running at pclk_hz / (h_total * v_total)
  Duration start{0};
  std::string mode = "line";  // line: one stream transaction per line; pixel: one per pixel clock
  std::string format = "grey8";  // 8-bit grey (colour images converted as IMREAD_GRAYSCALE does)
  CameraSourceConfig source;
};

struct TrafficConfig {
  std::string name;
  std::string port = "hp0";  // platform.bus.ports name the generator drives
  double read_fraction = 1.0;
  std::string pattern = "sequential";
  uint64_t base = 0x10000000;
  ByteSize size{1ull << 20};
  ByteSize stride{0};
  ByteSize burst_bytes{64};
  double bandwidth_MBps = 0.0;  // 0: back-to-back
  uint64_t outstanding = 1;     // transactions in flight at most
  uint64_t qos = 0;             // AxQOS
  Duration on{0};               // bursty: issue for `on`, then pause for `off`; 0 = always on
  Duration off{0};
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
  IpsConfig ips;
  CameraConfig camera;
  std::vector<TrafficConfig> traffic;
  SoftwareConfig software;
  RunConfig run;
  SourceMap source;
};

namespace config {
void bind(Binder& b, Ddr3Params& c);
void bind(Binder& b, TraceConfig& c);
void bind(Binder& b, RunConfig& c);
void bind(Binder& b, MemoryPreload& c);
void bind(Binder& b, DdrPortConfig& c);
void bind(Binder& b, DdrConfig& c);
void bind(Binder& b, BusPortConfig& c);
void bind(Binder& b, BusConfig& c);
void bind(Binder& b, CpuConfig& c);
void bind(Binder& b, PlatformConfig& c);
void bind(Binder& b, SoftwareConfig& c);
void bind(Binder& b, SoftwareConfig::Mapping& c);
void bind(Binder& b, SoftwareConfig::Track& c);
void bind(Binder& b, FastBriefConfig& c);
void bind(Binder& b, CorrelatorConfig& c);
void bind(Binder& b, IpsConfig& c);
void bind(Binder& b, CameraConfig& c);
void bind(Binder& b, TrafficConfig& c);
void bind(Binder& b, Scenario& c);
}  // namespace config

}  // namespace vp
