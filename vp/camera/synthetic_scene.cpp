#include "synthetic_scene.h"

#include <cmath>
#include <limits>
#include <opencv2/core/utility.hpp>
#include <stdexcept>

#include "vp/kernel/random.h"

namespace vp {

namespace {

constexpr double kRoomHalf = 3.0, kRoomHeight = 3.0;
constexpr double kWallCell = 0.25;
constexpr double kBoxMin[3] = {0.6, 0.6, 0.0}, kBoxMax[3] = {1.4, 1.4, 0.8};
constexpr double kBoxCell = 0.1;
constexpr double kEye = 1.5;                      // camera height
constexpr double kPitch = -10.0 * CV_PI / 180.0;  // looking slightly down

uint64_t mix(uint64_t a, uint64_t b) {
  uint64_t z = a ^ (b + 0x9E3779B97F4A7C15ull + (a << 6) + (a >> 2));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

cv::Matx33d look_rotation(double yaw, double pitch, double roll) {
  const cv::Vec3d forward(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                          std::sin(pitch));
  const cv::Vec3d up(0, 0, 1);
  cv::Vec3d right = cv::normalize(forward.cross(up));
  cv::Vec3d down = forward.cross(right);
  // Roll: turn right and down about the optical axis.
  const double c = std::cos(roll), s = std::sin(roll);
  const cv::Vec3d r = c * right + s * down, d = -s * right + c * down;
  return {r[0], d[0], forward[0], r[1], d[1], forward[1], r[2], d[2], forward[2]};
}

SyntheticScene::SyntheticScene(const std::string& scene, uint64_t seed) : seed_(seed) {
  if (scene != "room" && scene != "room_box")
    throw std::invalid_argument("unknown synthetic scene '" + scene + "'");
  const double h = kRoomHalf;
  // The room, seen from inside: floor, ceiling, four walls.
  faces_.push_back({2, 0.0, +1, 0, 1, -h, h, -h, h, kWallCell});
  faces_.push_back({2, kRoomHeight, -1, 0, 1, -h, h, -h, h, kWallCell});
  faces_.push_back({0, -h, +1, 1, 2, -h, h, 0, kRoomHeight, kWallCell});
  faces_.push_back({0, h, -1, 1, 2, -h, h, 0, kRoomHeight, kWallCell});
  faces_.push_back({1, -h, +1, 0, 2, -h, h, 0, kRoomHeight, kWallCell});
  faces_.push_back({1, h, -1, 0, 2, -h, h, 0, kRoomHeight, kWallCell});
  if (scene == "room_box") {
    const double* lo = kBoxMin;
    const double* hi = kBoxMax;
    faces_.push_back({2, hi[2], +1, 0, 1, lo[0], hi[0], lo[1], hi[1], kBoxCell});
    faces_.push_back({0, lo[0], -1, 1, 2, lo[1], hi[1], lo[2], hi[2], kBoxCell});
    faces_.push_back({0, hi[0], +1, 1, 2, lo[1], hi[1], lo[2], hi[2], kBoxCell});
    faces_.push_back({1, lo[1], -1, 0, 2, lo[0], hi[0], lo[2], hi[2], kBoxCell});
    faces_.push_back({1, hi[1], +1, 0, 2, lo[0], hi[0], lo[2], hi[2], kBoxCell});
  }
}

double SyntheticScene::intersect(const cv::Vec3d& o, const cv::Vec3d& d, int* face) const {
  double best = std::numeric_limits<double>::infinity();
  int best_face = -1;
  for (size_t i = 0; i < faces_.size(); ++i) {
    const Face& f = faces_[i];
    const double dn = d[f.axis] * f.facing;
    if (dn >= 0) continue;  // parallel, or looking at the face's back
    const double t = (f.position - o[f.axis]) / d[f.axis];
    if (t <= 1e-9 || t >= best) continue;
    const double u = o[f.u_axis] + t * d[f.u_axis], v = o[f.v_axis] + t * d[f.v_axis];
    if (u < f.u_min || u > f.u_max || v < f.v_min || v > f.v_max) continue;
    best = t;
    best_face = static_cast<int>(i);
  }
  if (face) *face = best_face;
  return best_face < 0 ? -1.0 : best;
}

uint8_t SyntheticScene::texture(int face, const cv::Vec3d& p) const {
  const Face& f = faces_[static_cast<size_t>(face)];
  const auto i = static_cast<int64_t>(std::floor((p[f.u_axis] - f.u_min) / f.cell));
  const auto j = static_cast<int64_t>(std::floor((p[f.v_axis] - f.v_min) / f.cell));
  const uint64_t h = mix(mix(mix(seed_, static_cast<uint64_t>(face)), static_cast<uint64_t>(i)),
                         static_cast<uint64_t>(j));
  return static_cast<uint8_t>(20 + h % 216);
}

uint64_t SyntheticScene::cell_key(int face, const cv::Vec3d& p) const {
  if (face < 0) return ~uint64_t{0};
  const Face& f = faces_[static_cast<size_t>(face)];
  const auto i = static_cast<int64_t>(std::floor((p[f.u_axis] - f.u_min) / f.cell));
  const auto j = static_cast<int64_t>(std::floor((p[f.v_axis] - f.v_min) / f.cell));
  return (static_cast<uint64_t>(face) << 48) ^ (static_cast<uint64_t>(i & 0xFFFFFF) << 24) ^
         static_cast<uint64_t>(j & 0xFFFFFF);
}

void SyntheticScene::render(const Pose& pose, const PinholeIntrinsics& k, cv::Mat& grey,
                            cv::Mat& depth) const {
  grey.create(k.height, k.width, CV_8UC1);
  depth.create(k.height, k.width, CV_16UC1);
  constexpr int n = kSamplesPerAxis;
  auto hit = [&](double u, double v, int* face) {
    const cv::Vec3d d = pose.R * k.ray(u, v);  // not normalised: t is in units of |d|
    const double t = intersect(pose.t, d, face);
    return pose.t + t * d;
  };
  // The texture cell seen at every pixel corner: a pixel whose four corners
  // see the same cell of the same face lies inside it (cells are convex
  // planar patches) and takes its grey level; the others are supersampled.
  std::vector<uint64_t> corner_cells(static_cast<size_t>(k.width + 1) * (k.height + 1));
  cv::parallel_for_(cv::Range(0, k.height + 1), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      for (int x = 0; x <= k.width; ++x) {
        int face = -1;
        const cv::Vec3d p = hit(x - 0.5, y - 0.5, &face);
        corner_cells[static_cast<size_t>(y) * (k.width + 1) + x] = cell_key(face, p);
      }
    }
  });
  // Rows are independent: parallel, and the result does not depend on the split.
  cv::parallel_for_(cv::Range(0, k.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      auto* g = grey.ptr<uint8_t>(y);
      auto* z = depth.ptr<uint16_t>(y);
      const uint64_t* above = &corner_cells[static_cast<size_t>(y) * (k.width + 1)];
      const uint64_t* below = above + (k.width + 1);
      for (int x = 0; x < k.width; ++x) {
        int face = -1;
        const cv::Vec3d centre = hit(x, y, &face);
        const bool uniform = above[x] == above[x + 1] && above[x] == below[x] &&
                             above[x] == below[x + 1] && cell_key(face, centre) == above[x];
        if (uniform) {
          g[x] = face < 0 ? 0 : texture(face, centre);
        } else {
          int sum = 0;
          for (int sy = 0; sy < n; ++sy) {
            for (int sx = 0; sx < n; ++sx) {
              // Sample centres spread evenly over the pixel's square.
              int f = -1;
              const cv::Vec3d p = hit(x - 0.5 + (sx + 0.5) / n, y - 0.5 + (sy + 0.5) / n, &f);
              sum += f < 0 ? 0 : texture(f, p);
            }
          }
          g[x] = static_cast<uint8_t>((sum + n * n / 2) / (n * n));
        }
        // The centre ray is R (u, v, 1): its camera-frame z is t itself.
        const double zc = face < 0 ? 0.0 : (pose.R.t() * (centre - pose.t))[2];
        z[x] = static_cast<uint16_t>(std::min(65535.0, std::round(zc * kDepthScale)));
      }
    }
  });
}

std::vector<SyntheticScene::Corner> SyntheticScene::corners() const {
  std::vector<Corner> out;
  for (size_t i = 0; i < faces_.size(); ++i) {
    const Face& f = faces_[i];
    const auto nu = static_cast<int>(std::lround((f.u_max - f.u_min) / f.cell));
    const auto nv = static_cast<int>(std::lround((f.v_max - f.v_min) / f.cell));
    for (int a = 2; a <= nu - 2; ++a) {
      for (int b = 2; b <= nv - 2; ++b) {
        cv::Vec3d p;
        p[f.axis] = f.position;
        p[f.u_axis] = f.u_min + a * f.cell;
        p[f.v_axis] = f.v_min + b * f.cell;
        out.push_back({p, static_cast<int>(i)});
      }
    }
  }
  return out;
}

Trajectory::Trajectory(const std::string& kind, double speed_mps, uint64_t seed)
    : kind_(kind), speed_(speed_mps) {
  if (kind != "circle" && kind != "line" && kind != "shake" && kind != "rotation")
    throw std::invalid_argument("unknown trajectory '" + kind + "'");
  Random random(seed, "camera/trajectory");
  for (double& p : phases_) p = 2 * CV_PI * random.uniform();
}

Pose Trajectory::at(double t) const {
  Pose pose;
  if (kind_ == "circle") {
    // Radius 1 m around the room's centre, looking outwards.
    constexpr double r = 1.0;
    const double a = speed_ * t / r;
    pose.t = {r * std::cos(a), r * std::sin(a), kEye};
    pose.R = look_rotation(a, kPitch, 0);
  } else if (kind_ == "line") {
    // Back and forth between x = -1 m and +1 m at y = -1 m, facing the +y wall.
    const double s = std::fmod(speed_ * t, 4.0);
    pose.t = {s < 2.0 ? -1.0 + s : 3.0 - s, -1.0, kEye};
    pose.R = look_rotation(CV_PI / 2, kPitch, 0);
  } else if (kind_ == "shake") {
    // Hand-held jitter about (0, -1, 1.5): a few centimetres and degrees,
    // sums of sines whose rate scales with the speed.
    const double w = 2 * CV_PI * (0.5 + speed_);
    auto wave = [&](int i) { return std::sin(w * t * (1.0 + 0.37 * i) + phases_[i]); };
    pose.t = {0.02 * wave(0), -1.0 + 0.02 * wave(1), kEye + 0.02 * wave(2)};
    const double deg = CV_PI / 180.0;
    pose.R = look_rotation(CV_PI / 2 + 1.5 * deg * wave(3), kPitch + 1.0 * deg * wave(4),
                           0.5 * deg * wave(5));
  } else {
    // Turning on the spot at the centre: speed_mps read as rad/s.
    pose.t = {0.0, 0.0, kEye};
    pose.R = look_rotation(speed_ * t, kPitch, 0);
  }
  return pose;
}

}  // namespace vp
