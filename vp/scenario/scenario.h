// The scenario: every parameter of a run. The platform's core (CPU, bus,
// DDR), the camera, the traffic, the software and the run are typed
// sections; the devices a platform registers (components.h: the VDMA, the
// DMA, the vision IPs) keep their own config structs, found by name in
// `devices`. Member initialisers are THE defaults (one place); each bind()
// declares a key's name, range and meaning once.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vp/bus/bus_config.h"
#include "vp/camera/camera_config.h"
#include "vp/config/document.h"
#include "vp/config/loader.h"
#include "vp/cpu/cpu_config.h"
#include "vp/fpga/fpga.h"
#include "vp/mem/ddr_config.h"
#include "vp/traffic/traffic_config.h"

namespace vp {

using config::SourceMap;

struct TraceConfig {
  std::vector<std::string> categories{"all"};
  std::string format = "json";  // json: trace.json; json.gz: trace.json.gz (long runs)
  Duration counter_window = Duration::from_us(10);
};

struct RunConfig {
  uint64_t frames = 10;
  Duration sim_time{0};
  uint64_t seed = 1;
  bool protocol_checks = true;  // a ProtocolChecker on every socket pair of the bus
  bool dump_features = false;   // features/frame_NNNNNN.csv: the lists the firmware reports
  bool dump_tracks = false;     // tracks.csv: the tracks the firmware reports
  bool dump_matches = false;    // matches.csv: the HOOFR matches the firmware reports
  bool dump_depth = false;      // depth/NNNNNN.png: the source's depth images
  TraceConfig trace;
  std::vector<std::string> vcd;  // waves.vcd: the signals matching these globs (empty: none)
};

struct PlatformConfig {
  CpuConfig cpu;
  BusConfig bus;
  DdrConfig ddr;
  FpgaConfig fpga;
};

struct SoftwareConfig {
  std::string
      firmware;  // an app name from sw/apps (build/firmware/NAME.elf) or an ELF path; empty: no CPU
  std::vector<std::string>
      dump_symbols;  // firmware data objects written to DIR/symbols/NAME.bin at the end
  // Where each stage of the vision pipeline runs: hw (its IP) or sw (the
  // CPU), by stage; the stages are the registered components'
  // (ComponentSection::stages), each hw unless the scenario says sw.
  struct Mapping {
    Mapping();
    std::map<std::string, std::string> stages;
    bool sw(const std::string& stage) const { return stages.at(stage) == "sw"; }
  } mapping;
  // The HOOFR front end (sw/apps/hoofr): which matches it accepts.
  struct Hoofr {
    uint64_t max_distance = 64;  // a match's Hamming distance at most (of 256)
    double ratio = 0.8;          // and below ratio x the second best's
  } hoofr;
  // The RGB-D front end (sw/apps/frontend, sw/slam): pose estimation and
  // the keyframe rule.
  struct Frontend {
    uint64_t hypotheses = 100;        // RANSAC samples per frame, at most
    double ransac_confidence = 0.99;  // ...fewer once an all-inlier sample is this likely
    double inlier_pixels = 2.0;       // reprojection error of an inlier
    uint64_t min_inliers = 12;        // fewer: tracking lost
    double min_inlier_ratio = 0.5;    // ...or fewer than this share of the correspondences
    double keyframe_translation_m = 0.10;
    double keyframe_rotation_deg = 5.0;
    double keyframe_inlier_ratio = 0.5;  // of the keyframe's points with depth
    double keyframe_flow_cells = 1.0;    // predicted image motion, in extractor cells
    // CPU extraction behind the camera: take the newest frame (skipping the
    // ones between) or every frame in order from a ring of frame_buffers.
    bool drop_late_frames = true;
    uint64_t frame_buffers = 8;
  } frontend;
  // Monocular EKF-SLAM with active search (sw/apps/slam_ekf, sw/slam/mono_slam.h).
  struct Slam {
    uint64_t max_landmarks = 20;   // the short-term map
    uint64_t max_updates = 6;      // observations per EKF update
    double search_sigma = 3.0;     // the search window and gate, in sigmas of the innovation
    uint64_t max_window = 24;      // the window's half-size cap, pixels
    uint64_t max_distance = 20;    // a match: Hamming distance at most this (of 128)
    uint64_t max_misses = 2;       // failed searches in a row a landmark survives
    uint64_t min_separation = 20;  // new landmarks this far (px) from the others
    double known_depth_m = 2.0;    // the first frame's landmarks' depth: the map's scale
    double known_depth_sigma_m = 0.2;
    double inverse_depth_sigma = 0.5;  // 1/m: a later landmark's depth prior
    double linearity_threshold = 0.1;  // Civera's index below which a landmark becomes a point
    double acceleration_sigma = 4.0;   // m/s^2, the constant-velocity model's impulse
    double angular_acceleration_sigma = 6.0;  // rad/s^2
    double pixel_sigma = 1.0;                 // an observation's noise
    bool drop_late_frames = true;             // behind the camera: the next frame it can still take
    uint64_t frame_buffers = 8;               // the VDMA's ring (CPU correlation reads from it)
  } slam;
  // The ISS benchmark's loop (sw/apps/compute): its length in guest
  // instructions is about 9 per round.
  struct Compute {
    uint64_t rounds = 5000000;
  } compute;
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

struct Scenario : config::Document {
  Scenario();  // every registered component's section, at its defaults
  PlatformConfig platform;
  config::ComponentConfigs devices;  // by component name: "vdma", "fast_brief", ...
  CameraConfig camera;
  std::vector<TrafficConfig> traffic;
  SoftwareConfig software;
  RunConfig run;

  // The config struct of the registered component `name`.
  template <class T>
  const T& device(const std::string& component) const {
    return devices.get<T>(component);
  }
  template <class T>
  T& device(const std::string& component) {
    return devices.get<T>(component);
  }

  void bind(config::Binder& b) override;
  std::unique_ptr<config::Document> fresh() const override { return std::make_unique<Scenario>(); }
  std::unique_ptr<config::Document> copy() const override {
    return std::make_unique<Scenario>(*this);
  }
  std::vector<std::string> derive() override;
  std::vector<std::string> validate() const override;
};

// The software section's own rules: values the firmware takes in another
// form than the scenario gives them.
void validate_software(const Scenario& s, config::Problems& p);

namespace config {
void bind(Binder& b, TraceConfig& c);
void bind(Binder& b, RunConfig& c);
void bind(Binder& b, PlatformConfig& c);
void bind(Binder& b, SoftwareConfig& c);
void bind(Binder& b, SoftwareConfig::Mapping& c);
void bind(Binder& b, SoftwareConfig::Frontend& c);
void bind(Binder& b, SoftwareConfig::Slam& c);
void bind(Binder& b, SoftwareConfig::Compute& c);
void bind(Binder& b, SoftwareConfig::Track& c);
void bind(Binder& b, SoftwareConfig::Hoofr& c);
void bind(Binder& b, Scenario& c);

// Reads a scenario file (loader.h's rules), then the cross-key rules.
Scenario load_scenario(const std::string& file, const std::vector<std::string>& overrides = {});
// A reference of every scenario key: path, kind, default, limits, meaning.
std::string key_reference();

// software.firmware as a file: an app name is SLAMVP_FIRMWARE_DIR/NAME.elf,
// anything with a '/' or ending in .elf a path relative to the scenario file.
// Empty when no firmware is set.
std::string firmware_path(const Scenario& scenario);
}  // namespace config

}  // namespace vp
