// What the camera's source knows about the truth, written next to the run:
// groundtruth.tum (TUM format: "stamp tx ty tz qx qy qz qw", camera to world,
// one line per frame that has a pose), intrinsics.yaml (when the source knows
// its camera), and depth/NNNNNN.png (16-bit, 5000 per metre, as TUM) per
// frame that has depth.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "geometry.h"
#include "image_source.h"

namespace vp {

class GroundTruthRecorder {
 public:
  // `dir` empty: record nothing (tools and unit tests).
  // `write_depth` false: poses and intrinsics only (run.dump_depth).
  explicit GroundTruthRecorder(std::filesystem::path dir, bool write_depth = true)
      : dir_(std::move(dir)), write_depth_(write_depth) {}

  void record(uint64_t frame, const SourceFrame& f);
  // Writes groundtruth.tum and intrinsics.yaml (if there is anything to say).
  void finish(const std::optional<PinholeIntrinsics>& intrinsics);

 private:
  std::filesystem::path dir_;
  bool write_depth_;
  std::string poses_;
};

}  // namespace vp
