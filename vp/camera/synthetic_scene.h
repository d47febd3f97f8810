// The synthetic source's world: a 6 m x 6 m x 3 m room (world z up, floor at
// z = 0, walls at x, y = +-3 m), optionally with a 0.8 m textured box on the
// floor, every face tiled with square cells of seeded random grey levels
// (20-235): where four cells meet there is a corner at a known 3-D position
// (an L-, T- or X-junction by the levels, so FAST finds many of them).
// Rendering casts rays through a pinhole camera: a pixel that lies inside one
// texture cell takes its grey level, a pixel on a cell or face edge averages
// 4 x 4 samples (box filter); depth is the camera-frame z where the pixel
// centre's ray hits. render() finds each sample's face from the intervals of
// its row that each face covers and intersects only that face's plane, and
// evaluates a row's samples only around its cells' edges (the runs between
// are proved, not guessed); render_with() can evaluate every sample and
// render_reference() casts every ray against every face (the tests compare
// all three).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "geometry.h"

namespace vp {

class SyntheticScene {
 public:
  struct Face {
    int axis;  // the face's plane is world[axis] = position
    double position;
    int facing;  // +1: the visible side looks towards +axis, -1 towards -axis
    int u_axis, v_axis;
    double u_min, u_max, v_min, v_max;
    double cell;  // checker cell size, metres
  };

  SyntheticScene(const std::string& scene, uint64_t seed);

  // Grey (CV_8UC1) and depth (CV_16UC1, 5000 per metre as TUM; 0: nothing hit).
  // Row by row: each face a row of samples sees covers one interval of it,
  // found from the face's bounds as linear inequalities in the column, so a
  // sample costs one face's plane intersection instead of a ray cast.
  // Along a row a cell is a run of samples: render() evaluates about two
  // samples at each cell edge and proves the rest of the run from them.
  void render(const Pose& pose, const PinholeIntrinsics& k, cv::Mat& grey, cv::Mat& depth) const;
  // The grey image alone (no depth computed: its division a pixel is a
  // sixth of the rendering), bit for bit render()'s.
  void render_grey(const Pose& pose, const PinholeIntrinsics& k, cv::Mat& grey) const;
  // How render_with() finds a row's runs: as render() does; skipping as far
  // as it may and halving until a skip is proved, without the guess of where
  // a cell ends (the proof on its own); or evaluating every sample. All
  // three draw the same image, bit for bit (what the tests check).
  enum class Sampling { kRuns, kRunsUnguided, kEverySample };
  void render_with(Sampling sampling, const Pose& pose, const PinholeIntrinsics& k, cv::Mat& grey,
                   cv::Mat* depth) const;
  // The same image by casting every sample's ray against every face: the
  // reference render() is tested against (and the renderer before it).
  void render_reference(const Pose& pose, const PinholeIntrinsics& k, cv::Mat& grey,
                        cv::Mat& depth) const;

  // Distance along `direction` (unit) to the first visible surface, or -1;
  // `face` receives its index.
  double intersect(const cv::Vec3d& origin, const cv::Vec3d& direction, int* face) const;
  uint8_t texture(int face, const cv::Vec3d& world_point) const;
  // The grey level of cell (i, j) of a face: seeded, 20..235.
  uint8_t level(int face, int64_t i, int64_t j) const;
  // Which texture cell of which face a point is in (all ones: nothing hit).
  uint64_t cell_key(int face, const cv::Vec3d& world_point) const;
  // cell_key()'s form of cell (i, j) of a face.
  static uint64_t pack_cell(int face, int64_t i, int64_t j) {
    return (static_cast<uint64_t>(face) << 48) ^ (static_cast<uint64_t>(i & 0xFFFFFF) << 24) ^
           static_cast<uint64_t>(j & 0xFFFFFF);
  }

  // Interior texture corners (four cells meeting, at least one cell from the
  // face's edges), with the face they lie on.
  struct Corner {
    cv::Vec3d point;
    int face;
  };
  std::vector<Corner> corners() const;
  const std::vector<Face>& faces() const { return faces_; }

  static constexpr double kDepthScale = 5000.0;  // depth PNG units per metre
  static constexpr int kSamplesPerAxis = 4;
  // A depth image's value for `units` (metres * kDepthScale):
  // min(65535, std::round(units)), rounding half away from zero, without a
  // libm call (exact for units >= 0: units - trunc(units) is exact).
  static uint16_t depth_units(double units) {
    if (!(units >= 0.0)) return static_cast<uint16_t>(std::min(65535.0, std::round(units)));
    return depth_units_of_nonnegative(units);
  }
  // depth_units() for units >= 0 (branch-free: a loop of them vectorises).
  static uint16_t depth_units_of_nonnegative(double units) {
    const double clamped = std::min(units, 65535.0);
    const auto whole = static_cast<int32_t>(clamped);
    return static_cast<uint16_t>(whole + (clamped - whole >= 0.5 ? 1 : 0));
  }

 private:
  std::vector<Face> faces_;
  uint64_t seed_;
};

// Camera motion for the synthetic source. All start at the room's centre
// region at 1.5 m height, looking horizontally and 10 degrees down.
class Trajectory {
 public:
  Trajectory(const std::string& kind, double speed_mps, uint64_t seed);
  Pose at(double t_seconds) const;

 private:
  std::string kind_;
  double speed_;
  double phases_[6];  // shake: seeded phases of its sines
};

// Camera axes from a viewing direction: yaw about world z, pitch up, roll about the optical axis.
cv::Matx33d look_rotation(double yaw, double pitch, double roll);

}  // namespace vp
