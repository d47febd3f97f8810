// What the firmware hands over through sim control (vp/periph/simctrl): the
// feature, track and correlation lists it reports and the end of each
// frame's processing. Decoded here from DDR into frames.csv's columns and
// the run's dumps (features/frame_NNNNNN.csv, tracks.csv, correlations.csv).
// A list that cannot be read names the frame and why; sim control turns it
// into the firmware's bus error.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "vp/kernel/frame_table.h"
#include "vp/periph/simctrl/simctrl.h"

namespace vp {

class Device;
class FastBriefIp;
class GroundTruthRecorder;
class HoofrExtractIp;
class StatsRegistry;
class Counter;
class Histogram;

class FirmwareReports {
 public:
  // `read`: a debug read of the DDR at a physical address (throws on failure).
  using DebugRead = std::function<void(uint64_t address, uint8_t* data, unsigned length)>;

  // The platform's enabled components by name (nullptr: not in it).
  using DeviceLookup = std::function<const Device*(const std::string& name)>;

  // With a vision IP (a component with a software.mapping stage), a frame is
  // done when the firmware has processed it: frames.csv gains t_pose_ns,
  // processed, matches. With the HOOFR IPs, frames.csv gains the stages'
  // durations (extract_ns, match_ns) and metrics the front end's figures
  // (`stats`, `cpu_hz`: the CPU's clock, for cycles per match).
  // With the RGB-D front end (the HOOFR IPs and a depth stream), frames.csv
  // gains pose_ns. A firmware that reports poses (`poses`): frames.csv
  // gains tracking_lost, keyframe and inliers, and the run trajectory.tum
  // and ate.json (against `truth`), metrics "slam".
  struct Options {
    bool enabled = false;                       // found from the devices
    const HoofrExtractIp* extractor = nullptr;  // found from the devices
    bool dump_matches = false;
    uint64_t cpu_hz = 0;
    bool frontend = false;  // found from the devices: a depth stream, the three stages
    // The firmware reports poses (SLAMVP_REPORTS_POSES in its ELF): frames.csv
    // gains tracking_lost, keyframe and inliers; the run trajectory.tum and
    // ate.json (against `truth`, Sim(3)-aligned for a scale-free estimate).
    bool poses = false;
    const GroundTruthRecorder* truth = nullptr;
  };
  FirmwareReports(FrameTable& frames, StatsRegistry& stats, uint64_t ddr_base, uint64_t ddr_size,
                  DebugRead read, const DeviceLookup& device, bool dump_features, bool dump_tracks,
                  const Options& options, std::filesystem::path output_dir);

  // Each returns why the report cannot be taken (empty: taken).
  std::string take_report(const SimControl::Report& r);
  std::string take_frame_done(const SimControl::FrameDone& f);
  std::string take_stage(const SimControl::Stage& s);
  // run.dump_tracks: tracks.csv and correlations.csv in the output
  // directory, written as the reports come (memory flat in run length);
  // this completes them. Throws std::runtime_error naming a file it could
  // not write.
  void finish_dumps();
  // The front end's trajectory.tum and ate.json (and metrics' "slam"), from
  // the poses reported; called at the end of the run, before the metrics
  // are written. Throws std::runtime_error naming a file it cannot write.
  void finish_trajectory();

 private:
  std::string take_feature_report(const SimControl::Report& r);
  std::string take_track_report(const SimControl::Report& r);
  std::string take_keypoint_report(const SimControl::Report& r);
  std::string take_match_report(const SimControl::Report& r);
  std::string take_pose_report(const SimControl::Report& r);
  std::string outside_ddr(uint64_t address, uint64_t bytes) const;

  FrameTable& frames_;
  uint64_t ddr_base_, ddr_size_;
  DebugRead read_;
  const FastBriefIp* fast_brief_;
  int pose_column_ = -1;  // t_pose_ns: the firmware has processed the frame
  int processed_column_ = -1, matches_column_ = -1;
  bool dump_features_, dump_tracks_;
  std::filesystem::path output_dir_;
  struct Dump {
    std::filesystem::path path;
    std::ofstream out;
  };
  Dump tracks_, correlations_;  // open with dump_tracks and an output directory
  Dump matches_;                // open with dump_matches and an output directory
  Options hoofr_;               // the options, and what the HOOFR IPs give the reports
  int stage_columns_[SIMCTRL_STAGES] = {-1, -1, -1};
  int stage_done_columns_[SIMCTRL_STAGES] = {-1, -1, -1};  // t_NAME_ns: when it ended
  Histogram* stage_times_[SIMCTRL_STAGES] = {nullptr, nullptr, nullptr};
  int lost_column_ = -1, keyframe_column_ = -1, inliers_column_ = -1;
  std::map<uint32_t, simctrl_pose> poses_;  // by frame
  nlohmann::json slam_ = nullptr;           // metrics' "slam", once finish_trajectory ran
  Histogram *keypoints_per_frame_ = nullptr, *matches_per_frame_ = nullptr;
  Histogram* extract_latency_ = nullptr;  // frame start to its keypoints in memory
  Counter* comparisons_ = nullptr;
  uint64_t match_stage_ps_ = 0;
};

}  // namespace vp
