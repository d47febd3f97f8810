#include "firmware_reports.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "ip/fast_brief/model.h"
#include "ip/hoofr_extract/model.h"
#include "ip/hoofr_match/regs.h"
#include "vp/camera/geometry.h"
#include "vp/camera/ground_truth.h"
#include "vp/config/units.h"
#include "vp/eval/trajectory.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/files.h"
#include "vp/kernel/stats.h"
#include "vp/scenario/components.h"

namespace vp {

namespace {
constexpr const char* kStageNames[SIMCTRL_STAGES] = {"extract", "match", "pose"};
}  // namespace

FirmwareReports::FirmwareReports(FrameTable& frames, StatsRegistry& stats, uint64_t ddr_base,
                                 uint64_t ddr_size, DebugRead read, const DeviceLookup& device,
                                 bool dump_features, bool dump_tracks, const Options& options,
                                 std::filesystem::path output_dir)
    : frames_(frames),
      ddr_base_(ddr_base),
      ddr_size_(ddr_size),
      read_(std::move(read)),
      fast_brief_(dynamic_cast<const FastBriefIp*>(device("fast_brief"))),
      dump_features_(dump_features),
      dump_tracks_(dump_tracks),
      output_dir_(std::move(output_dir)),
      hoofr_(options) {
  // The lists this module decodes are those IPs' record formats.
  hoofr_.extractor = dynamic_cast<const HoofrExtractIp*>(device("hoofr_extract"));
  hoofr_.enabled = hoofr_.extractor || device("hoofr_match");
  hoofr_.frontend = hoofr_.enabled && device("depth_vdma");  // the HOOFR IPs with depth
  // A vision IP: a component that runs a software.mapping stage.
  bool has_vision_ip = false;
  for (const ComponentSection& c : component_sections())
    has_vision_ip |= !c.stages.empty() && device(c.name);
  if (dump_tracks_ && !output_dir_.empty()) {
    for (auto [dump, name, header] :
         {std::tuple{&tracks_, "tracks.csv", "frame,track,x,y,distance\n"},
          std::tuple{&correlations_, "correlations.csv", "frame,slot,valid,distance,x,y\n"}}) {
      dump->path = output_dir_ / name;
      dump->out.open(dump->path, std::ios::binary);
      dump->out << header;
      if (!dump->out)
        throw std::runtime_error(dump->path.string() + ": cannot write: " + std::strerror(errno));
    }
  }
  if (hoofr_.dump_matches && !output_dir_.empty()) {
    matches_.path = output_dir_ / "matches.csv";
    matches_.out.open(matches_.path, std::ios::binary);
    matches_.out << "frame,query,best,best_distance,second_distance,accepted\n";
    if (!matches_.out)
      throw std::runtime_error(matches_.path.string() + ": cannot write: " + std::strerror(errno));
  }
  if (has_vision_ip) {
    pose_column_ = frames.add_time_column("t_pose_ns", true);
    processed_column_ = frames.add_count_column("processed");
    matches_column_ = frames.add_count_column("matches");
  }
  if (hoofr_.enabled) {
    // The stages' durations, and when the extraction and the matching ended
    // (the pose's end is t_pose_ns, the frame's end).
    const uint32_t stages = hoofr_.frontend ? SIMCTRL_STAGES : SIMCTRL_STAGE_POSE;
    for (uint32_t i = 0; i < stages; ++i) {
      stage_columns_[i] = frames.add_count_column(std::string(kStageNames[i]) + "_ns");
      stage_times_[i] = &stats.histogram(std::string("stages.") + kStageNames[i] + "_ms", 1e-9);
    }
    for (uint32_t i = 0; i < SIMCTRL_STAGE_POSE; ++i)
      stage_done_columns_[i] =
          frames.add_time_column(std::string("t_") + kStageNames[i] + "_ns", false);
    keypoints_per_frame_ = &stats.histogram("hoofr.keypoints_per_frame");
    extract_latency_ = &stats.histogram("hoofr.extract_latency_ms", 1e-9);
    matches_per_frame_ = &stats.histogram("hoofr.matches_per_frame");
    comparisons_ = &stats.counter("hoofr.comparisons");
    // The match stage as the firmware sees it (IP: programming, the IP's
    // command, the interrupt), per candidate comparison.
    stats.value("hoofr.match_ns_per_comparison", [this]() -> nlohmann::json {
      const uint64_t n = comparisons_->value();
      return n ? static_cast<double>(match_stage_ps_) * 1e-3 / static_cast<double>(n) : 0.0;
    });
    stats.value("hoofr.cpu_cycles_per_match", [this]() -> nlohmann::json {
      const uint64_t n = comparisons_->value();
      return n ? static_cast<double>(match_stage_ps_) * 1e-12 * static_cast<double>(hoofr_.cpu_hz) /
                     static_cast<double>(n)
               : 0.0;
    });
  }
  if (hoofr_.poses) {
    lost_column_ = frames.add_count_column("tracking_lost");
    keyframe_column_ = frames.add_count_column("keyframe");
    inliers_column_ = frames.add_count_column("inliers");
    stats.value("slam", [this] { return slam_; });
  }
}

std::string FirmwareReports::take_report(const SimControl::Report& r) {
  switch (r.kind) {
    case SIMCTRL_REPORT_FEATURES:
      return take_feature_report(r);
    case SIMCTRL_REPORT_KEYPOINTS:
      return take_keypoint_report(r);
    case SIMCTRL_REPORT_MATCHES:
      return take_match_report(r);
    case SIMCTRL_REPORT_POSE:
      return take_pose_report(r);
    default:
      return take_track_report(r);
  }
}

std::string FirmwareReports::outside_ddr(uint64_t address, uint64_t bytes) const {
  if (address >= ddr_base_ && address + bytes <= ddr_base_ + ddr_size_) return {};
  return "the list at " + format_hex(address) + " (" + std::to_string(bytes) +
         " bytes) is not inside the DDR";
}

std::string FirmwareReports::take_feature_report(const SimControl::Report& r) {
  const std::string what = "feature report for frame " + std::to_string(r.frame) + ": ";
  const uint64_t bytes = uint64_t{r.count} * FAST_BRIEF_RECORD_BYTES;
  if (r.count > 65535) return what + std::to_string(r.count) + " records, more than 65535";
  if (!frames_.has_started(r.frame)) return what + "the camera has not started that frame";
  if (const std::string problem = outside_ddr(r.address, bytes); !problem.empty())
    return what + problem;
  std::vector<fast_brief_record> records(r.count);
  if (r.count)
    read_(r.address, reinterpret_cast<uint8_t*>(records.data()), static_cast<unsigned>(bytes));
  std::string csv = "x,y,score,descriptor\n";
  static const char* const hex = "0123456789abcdef";
  for (size_t i = 0; i < records.size(); ++i) {
    const fast_brief_record& f = records[i];
    if (f.kind != FAST_BRIEF_KIND_FEATURE)
      return what + "record " + std::to_string(i) + " at " +
             format_hex(r.address + i * FAST_BRIEF_RECORD_BYTES) +
             " is not a feature record (kind " + std::to_string(f.kind) + ")";
    csv += std::to_string(f.x) + "," + std::to_string(f.y) + "," + std::to_string(f.score) + ",";
    for (uint8_t b : f.u.descriptor) {
      csv += hex[b >> 4];
      csv += hex[b & 15];
    }
    csv += "\n";
  }
  // With the IP, frames.csv has the frame's list in memory as the IP's DMA
  // put it there; a list the firmware made itself is in memory when reported.
  if (fast_brief_ && !frames_.is_set(r.frame, fast_brief_->time_column())) {
    frames_.set_count(r.frame, fast_brief_->count_column(), r.count);
    frames_.set_time(r.frame, fast_brief_->time_column(), r.at);
  }
  if (dump_features_ && !output_dir_.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06u.csv", static_cast<unsigned>(r.frame));
    std::filesystem::create_directories(output_dir_ / "features");
    write_text_file(output_dir_ / "features" / name, csv);
  }
  return {};
}

std::string FirmwareReports::take_track_report(const SimControl::Report& r) {
  // Tracks and correlations: 12-byte records each (simctrl/regs.h).
  static_assert(sizeof(simctrl_track) == 12 && sizeof(simctrl_correlation) == 12);
  const bool tracks = r.kind == SIMCTRL_REPORT_TRACKS;
  const std::string what = std::string(tracks ? "track" : "correlation") + " report for frame " +
                           std::to_string(r.frame) + ": ";
  const uint64_t bytes = uint64_t{r.count} * sizeof(simctrl_track);
  if (r.count > 4096) return what + std::to_string(r.count) + " records, more than 4096";
  if (const std::string problem = outside_ddr(r.address, bytes); !problem.empty())
    return what + problem;
  std::vector<uint8_t> bytes_read(bytes);
  if (r.count) read_(r.address, bytes_read.data(), static_cast<unsigned>(bytes));
  for (uint32_t i = 0; i < r.count; ++i) {
    const uint8_t* p = bytes_read.data() + 12 * i;
    if (tracks) {
      simctrl_track t;
      std::memcpy(&t, p, sizeof t);
      if (tracks_.out.is_open())
        tracks_.out << std::to_string(r.frame) + "," + std::to_string(t.track) + "," +
                           std::to_string(t.x) + "," + std::to_string(t.y) + "," +
                           std::to_string(t.distance) + "\n";
    } else {
      simctrl_correlation c;
      std::memcpy(&c, p, sizeof c);
      if (correlations_.out.is_open())
        correlations_.out << std::to_string(r.frame) + "," + std::to_string(c.slot) + "," +
                                 std::to_string(c.valid ? 1 : 0) + "," +
                                 std::to_string(c.distance) + "," + std::to_string(c.x) + "," +
                                 std::to_string(c.y) + "\n";
    }
  }
  return {};
}

std::string FirmwareReports::take_frame_done(const SimControl::FrameDone& f) {
  if (!frames_.has_started(f.frame))
    return "frame done for frame " + std::to_string(f.frame) + ": the camera has not started it";
  if (pose_column_ < 0) return {};
  frames_.set_count(f.frame, processed_column_, f.processed ? 1 : 0);
  if (!f.processed) {
    frames_.skip(f.frame);
    return {};
  }
  frames_.set_count(f.frame, matches_column_, f.matches);
  frames_.set_time(f.frame, pose_column_, f.at);
  return {};
}

std::string FirmwareReports::take_keypoint_report(const SimControl::Report& r) {
  const std::string what = "keypoint report for frame " + std::to_string(r.frame) + ": ";
  if (!hoofr_.enabled) return what + "no HOOFR IP in this platform";
  const uint64_t bytes = uint64_t{r.count} * HOOFR_RECORD_BYTES;
  if (r.count > 65535) return what + std::to_string(r.count) + " records, more than 65535";
  if (!frames_.has_started(r.frame)) return what + "the camera has not started that frame";
  if (const std::string problem = outside_ddr(r.address, bytes); !problem.empty())
    return what + problem;
  std::vector<hoofr_record> records(r.count);
  if (r.count)
    read_(r.address, reinterpret_cast<uint8_t*>(records.data()), static_cast<unsigned>(bytes));
  std::string csv = "x,y,cell,response,descriptor\n";
  static const char* const hex = "0123456789abcdef";
  for (size_t i = 0; i < records.size(); ++i) {
    const hoofr_record& k = records[i];
    if (k.kind != HOOFR_KIND_KEYPOINT)
      return what + "record " + std::to_string(i) + " at " +
             format_hex(r.address + i * HOOFR_RECORD_BYTES) + " is not a keypoint record (kind " +
             std::to_string(k.kind) + ")";
    csv += std::to_string(k.x) + "," + std::to_string(k.y) + "," + std::to_string(k.cell) + "," +
           std::to_string(k.u.keypoint.response) + ",";
    for (uint8_t b : k.u.keypoint.descriptor) {
      csv += hex[b >> 4];
      csv += hex[b & 15];
    }
    csv += "\n";
  }
  keypoints_per_frame_->add(r.count);
  // With the IP, frames.csv has the list in memory as its DMA put it there;
  // a list the firmware made itself is in memory when reported.
  const HoofrExtractIp* ip = hoofr_.extractor;
  if (ip && !frames_.is_set(r.frame, ip->time_column())) {
    frames_.set_count(r.frame, ip->count_column(), r.count);
    frames_.set_time(r.frame, ip->time_column(), r.at);
  }
  if (ip) {
    if (const auto latency = frames_.since_start_ps(r.frame, ip->time_column()))
      extract_latency_->add(*latency);
  }
  if (dump_features_ && !output_dir_.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06u.csv", static_cast<unsigned>(r.frame));
    std::filesystem::create_directories(output_dir_ / "hoofr");
    write_text_file(output_dir_ / "hoofr" / name, csv);
  }
  return {};
}

std::string FirmwareReports::take_match_report(const SimControl::Report& r) {
  static_assert(sizeof(simctrl_match) == 12);
  const std::string what = "match report for frame " + std::to_string(r.frame) + ": ";
  if (!hoofr_.enabled) return what + "no HOOFR IP in this platform";
  const uint64_t bytes = uint64_t{r.count} * sizeof(simctrl_match);
  if (r.count > 65535) return what + std::to_string(r.count) + " records, more than 65535";
  if (!frames_.has_started(r.frame)) return what + "the camera has not started that frame";
  if (const std::string problem = outside_ddr(r.address, bytes); !problem.empty())
    return what + problem;
  std::vector<simctrl_match> matches(r.count);
  if (r.count)
    read_(r.address, reinterpret_cast<uint8_t*>(matches.data()), static_cast<unsigned>(bytes));
  uint64_t accepted = 0, comparisons = 0;
  const auto field = [](uint16_t v) {
    return v == HOOFR_MATCH_NONE ? std::string() : std::to_string(v);
  };
  std::string csv;
  for (const simctrl_match& m : matches) {
    accepted += m.accepted ? 1 : 0;
    comparisons += m.candidates;
    csv += std::to_string(r.frame) + "," + std::to_string(m.query) + "," + field(m.best) + "," +
           field(m.best_distance) + "," + field(m.second_distance) + "," +
           (m.accepted ? "1" : "0") + "\n";
  }
  matches_per_frame_->add(accepted);
  comparisons_->add(comparisons);
  if (matches_.out.is_open()) matches_.out << csv;
  return {};
}

std::string FirmwareReports::take_stage(const SimControl::Stage& st) {
  const std::string name = kStageNames[st.stage];
  if (!hoofr_.enabled) return "stage " + name + ": no HOOFR IP in this platform";
  if (stage_columns_[st.stage] < 0)
    return "stage " + name + ": no depth stream in this platform (platform.depth_vdma)";
  if (!frames_.has_started(st.frame))
    return "stage " + name + " for frame " + std::to_string(st.frame) +
           ": the camera has not started it";
  const uint64_t ps = to_ps(st.end - st.begin);
  stage_times_[st.stage]->add(ps);
  frames_.set_count(st.frame, stage_columns_[st.stage], ps / 1000);
  if (stage_done_columns_[st.stage] >= 0)
    frames_.set_time(st.frame, stage_done_columns_[st.stage], st.end);
  if (st.stage == SIMCTRL_STAGE_MATCH) match_stage_ps_ += ps;
  return {};
}

std::string FirmwareReports::take_pose_report(const SimControl::Report& r) {
  static_assert(sizeof(simctrl_pose) == 112);
  const std::string what = "pose report for frame " + std::to_string(r.frame) + ": ";
  if (!hoofr_.poses)
    return what + "the firmware does not declare pose reports (SLAMVP_REPORTS_POSES, needs.h)";
  if (r.count != 1) return what + std::to_string(r.count) + " poses, a report has one";
  if (!frames_.has_started(r.frame)) return what + "the camera has not started that frame";
  if (const std::string problem = outside_ddr(r.address, sizeof(simctrl_pose)); !problem.empty())
    return what + problem;
  simctrl_pose pose;
  read_(r.address, reinterpret_cast<uint8_t*>(&pose), sizeof pose);
  if (pose.frame != r.frame)
    return what + "the pose at " + format_hex(r.address) + " is of frame " +
           std::to_string(pose.frame);
  for (double v : pose.rotation)
    if (!std::isfinite(v)) return what + "the rotation is not finite";
  for (double v : pose.translation)
    if (!std::isfinite(v)) return what + "the translation is not finite";
  if (poses_.count(r.frame)) return what + "the frame has a pose already";
  poses_[r.frame] = pose;
  frames_.set_count(r.frame, lost_column_, (pose.flags & SIMCTRL_POSE_LOST) ? 1 : 0);
  frames_.set_count(r.frame, keyframe_column_, (pose.flags & SIMCTRL_POSE_KEYFRAME) ? 1 : 0);
  frames_.set_count(r.frame, inliers_column_, pose.inliers);
  return {};
}

void FirmwareReports::finish_trajectory() {
  if (!hoofr_.poses) return;
  // trajectory.tum: the frames' capture timestamps, camera to world, all
  // the digits a double has (the co-verification compares them as text).
  std::string text =
      "# estimated trajectory: timestamp tx ty tz qx qy qz qw (camera to world, "
      "metres; the first frame's camera is the world)\n";
  std::vector<TimedPose> estimate, truth;
  uint64_t lost = 0, keyframes = 0;
  // A monocular estimate has the map's own scale: aligned to the truth by
  // Sim(3) (Umeyama with scale), the scale reported.
  bool scale_free = false;
  for (const auto& [frame, p] : poses_) {
    scale_free = scale_free || (p.flags & SIMCTRL_POSE_SCALE_FREE);
    const GroundTruthRecorder::FrameTruth* t = hoofr_.truth ? hoofr_.truth->frame(frame) : nullptr;
    const cv::Matx33d R(p.rotation);
    const cv::Vec4d q = quaternion_of(R);
    char line[320];
    std::snprintf(line, sizeof line, "%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                  t ? t->stamp_text.c_str() : std::to_string(frame).c_str(), p.translation[0],
                  p.translation[1], p.translation[2], q[0], q[1], q[2], q[3]);
    text += line;
    lost += (p.flags & SIMCTRL_POSE_LOST) ? 1 : 0;
    keyframes += (p.flags & SIMCTRL_POSE_KEYFRAME) ? 1 : 0;
    if (t && t->pose) {
      TimedPose e{t->stamp,
                  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(p.rotation),
                  Eigen::Vector3d(p.translation[0], p.translation[1], p.translation[2])};
      TimedPose g{t->stamp, Eigen::Matrix3d(),
                  Eigen::Vector3d(t->pose->t[0], t->pose->t[1], t->pose->t[2])};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) g.R(i, j) = t->pose->R(i, j);
      estimate.push_back(e);
      truth.push_back(g);
    }
  }
  nlohmann::json slam;
  slam["frames"] = poses_.size();
  slam["tracking_lost"] = lost;
  slam["keyframes"] = keyframes;
  slam["with_ground_truth"] = estimate.size();
  if (estimate.size() >= 3) {
    const nlohmann::json error = to_json(trajectory_error(estimate, truth, 1.0, scale_free));
    for (const auto& [key, value] : error.items()) slam[key] = value;
  } else {
    slam["ate_m"] = nullptr;  // fewer than three poses with ground truth: no alignment
  }
  slam_ = slam;
  if (output_dir_.empty()) return;
  write_text_file(output_dir_ / "trajectory.tum", text);
  write_text_file(output_dir_ / "ate.json", slam.dump(2) + "\n");
}

void FirmwareReports::finish_dumps() {
  for (Dump* dump : {&tracks_, &correlations_, &matches_}) {
    if (!dump->out.is_open()) continue;
    dump->out.close();
    if (!dump->out)
      throw std::runtime_error(dump->path.string() + ": cannot write: " + std::strerror(errno));
  }
}

}  // namespace vp
