// What the camera's source knows about the truth, written next to the run:
// groundtruth.tum (TUM format: "stamp tx ty tz qx qy qz qw", camera to world,
// one line per frame that has a pose), intrinsics.yaml (when the source knows
// its camera), and depth/NNNNNN.png (16-bit, 5000 per metre, as TUM) per
// frame that has depth.
#pragma once

#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "geometry.h"
#include "image_source.h"
#include "vp/kernel/background_queue.h"

namespace vp {

// A frame's timestamp as the truth and the trajectory write it: the data
// set's own text, or seconds with 9 decimals.
std::string stamp_text(double stamp, const std::string& data_set_text);

class GroundTruthRecorder {
 public:
  // `dir` empty: record nothing (tools and unit tests).
  // `write_depth` false: poses and intrinsics only (run.dump_depth).
  explicit GroundTruthRecorder(std::filesystem::path dir, bool write_depth = true)
      : dir_(std::move(dir)),
        write_depth_(write_depth),
        depth_writer_(kDepthQueue, [this](DepthImage& d) { write_depth_image(d); }) {}
  GroundTruthRecorder(const GroundTruthRecorder&) = delete;
  GroundTruthRecorder& operator=(const GroundTruthRecorder&) = delete;

  void record(uint64_t frame, const SourceFrame& f);

  // What the evaluation of a trajectory needs of each frame (kept with
  // keep_frames(true) only: memory grows with the run).
  struct FrameTruth {
    double stamp;
    std::string stamp_text;  // as groundtruth.tum writes it
    std::optional<Pose> pose;
  };
  void keep_frames(bool keep) { keep_frames_ = keep; }
  const FrameTruth* frame(uint64_t n) const {
    const auto it = frames_.find(n);
    return it == frames_.end() ? nullptr : &it->second;
  }
  // Writes groundtruth.tum and intrinsics.yaml (if there is anything to say)
  // once every depth image is written. Throws std::runtime_error naming a
  // depth image that could not be written (as record() does for one that
  // failed before it).
  void finish(const std::optional<PinholeIntrinsics>& intrinsics);

 private:
  // Depth PNGs are encoded on a host thread of their own (zlib is a tenth of
  // a streaming run's time), at most kDepthQueue frames behind the camera so
  // memory stays flat; the files are the same bytes imwrite gives inline.
  static constexpr size_t kDepthQueue = 4;
  struct DepthImage {
    std::string path;
    cv::Mat depth;  // the source's frame: nobody writes to it after record()
  };
  void write_depth_image(DepthImage& d);  // on the writer's thread
  std::string depth_error() const;        // the first image that could not be written, or ""

  std::filesystem::path dir_;
  bool write_depth_;
  bool depth_directory_ = false;  // created
  mutable std::mutex error_mutex_;
  std::string depth_error_;

  bool keep_frames_ = false;
  std::string poses_;
  std::map<uint64_t, FrameTruth> frames_;
  BackgroundQueue<DepthImage> depth_writer_;  // last: its thread ends before the rest goes
};

}  // namespace vp
