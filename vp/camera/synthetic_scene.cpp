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

uint8_t SyntheticScene::level(int face, int64_t i, int64_t j) const {
  const uint64_t h = mix(mix(mix(seed_, static_cast<uint64_t>(face)), static_cast<uint64_t>(i)),
                         static_cast<uint64_t>(j));
  return static_cast<uint8_t>(20 + h % 216);
}

uint8_t SyntheticScene::texture(int face, const cv::Vec3d& p) const {
  const Face& f = faces_[static_cast<size_t>(face)];
  const auto i = static_cast<int64_t>(std::floor((p[f.u_axis] - f.u_min) / f.cell));
  const auto j = static_cast<int64_t>(std::floor((p[f.v_axis] - f.v_min) / f.cell));
  return level(face, i, j);
}

uint64_t SyntheticScene::cell_key(int face, const cv::Vec3d& p) const {
  if (face < 0) return ~uint64_t{0};
  const Face& f = faces_[static_cast<size_t>(face)];
  const auto i = static_cast<int64_t>(std::floor((p[f.u_axis] - f.u_min) / f.cell));
  const auto j = static_cast<int64_t>(std::floor((p[f.v_axis] - f.v_min) / f.cell));
  return (static_cast<uint64_t>(face) << 48) ^ (static_cast<uint64_t>(i & 0xFFFFFF) << 24) ^
         static_cast<uint64_t>(j & 0xFFFFFF);
}

void SyntheticScene::render_reference(const Pose& pose, const PinholeIntrinsics& k, cv::Mat& grey,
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

namespace {

// The faces one row of samples sees. Along image row v the ray of column u is
// d(u) = A + u B (world frame, not normalised: t is in units of |d| and the
// camera-frame z of a hit is t itself). For a face on the plane
// world[a] = p, t(u) = (p - o_a) / d_a(u) and the hit's in-plane coordinates
// are o_U + t(u) d_U(u), o_V + t(u) d_V(u): each bound of the face is a linear
// inequality in u, so the face covers one interval of the row.
struct RowFace {
  int face;
  double lo, hi;  // the interval of u
  int a, ua, va;
  double c;  // p - o_a
  double Aa, Ba, Au, Bu, Av, Bv, ou, ov;
  double umin, vmin, inv_cell;
  bool box;  // a box face: nearer than any room face it overlaps
};

// floor() of a value well inside int64's range, without a libm call.
inline int64_t floor_int(double x) {
  const auto i = static_cast<int64_t>(x);
  return i - (x < static_cast<double>(i));
}

struct Row {
  std::vector<RowFace> faces;  // the box's first
};

// The u where alpha + beta u >= 0 holds, intersected into [lo, hi].
void keep(double alpha, double beta, double& lo, double& hi) {
  if (beta > 0) {
    lo = std::max(lo, -alpha / beta);
  } else if (beta < 0) {
    hi = std::min(hi, -alpha / beta);
  } else if (alpha < 0) {
    lo = 1, hi = 0;  // never
  }
}

}  // namespace

void SyntheticScene::render(const Pose& pose, const PinholeIntrinsics& k, cv::Mat& grey,
                            cv::Mat& depth) const {
  grey.create(k.height, k.width, CV_8UC1);
  depth.create(k.height, k.width, CV_16UC1);
  constexpr int n = kSamplesPerAxis;
  const cv::Vec3d o = pose.t;
  const cv::Vec3d B = pose.R * cv::Vec3d(1.0 / k.fx, 0, 0);
  const double u_first = -0.5, u_last = k.width - 0.5;
  const size_t box_from = faces_.size() > 6 ? 6 : faces_.size();

  // The faces row v sees, each with its interval of u (slightly widened: a
  // sample between two intervals by rounding finds its face by ray casting).
  auto setup = [&](double v, Row& row) {
    row.faces.clear();
    const cv::Vec3d A = pose.R * cv::Vec3d(-k.cx / k.fx, (v - k.cy) / k.fy, 1.0);
    for (size_t i = 0; i < faces_.size(); ++i) {
      const Face& f = faces_[i];
      RowFace r;
      r.face = static_cast<int>(i);
      r.a = f.axis, r.ua = f.u_axis, r.va = f.v_axis;
      r.c = f.position - o[f.axis];
      if (r.c * f.facing >= 0) continue;  // the camera is behind the face's plane
      r.Aa = A[r.a], r.Ba = B[r.a], r.Au = A[r.ua], r.Bu = B[r.ua], r.Av = A[r.va], r.Bv = B[r.va];
      r.ou = o[r.ua], r.ov = o[r.va];
      r.umin = f.u_min, r.vmin = f.v_min, r.inv_cell = 1.0 / f.cell;
      r.box = i >= box_from;
      // Rays towards the face's visible side: s d_a > 0 with s = -facing.
      const double s = -f.facing;
      double lo = u_first - 1.0, hi = u_last + 1.0;
      keep(s * r.Aa, s * r.Ba, lo, hi);
      // In-plane bounds: s (c N - q D) >= 0 for coordinate >= its minimum,
      // s (q D - c N) >= 0 for <= its maximum (q: the bound minus o).
      const double qu0 = f.u_min - r.ou, qu1 = f.u_max - r.ou;
      const double qv0 = f.v_min - r.ov, qv1 = f.v_max - r.ov;
      keep(s * (r.c * r.Au - qu0 * r.Aa), s * (r.c * r.Bu - qu0 * r.Ba), lo, hi);
      keep(s * (qu1 * r.Aa - r.c * r.Au), s * (qu1 * r.Ba - r.c * r.Bu), lo, hi);
      keep(s * (r.c * r.Av - qv0 * r.Aa), s * (r.c * r.Bv - qv0 * r.Ba), lo, hi);
      keep(s * (qv1 * r.Aa - r.c * r.Av), s * (qv1 * r.Ba - r.c * r.Bv), lo, hi);
      if (!(lo <= hi)) continue;
      r.lo = lo, r.hi = hi;
      row.faces.push_back(r);
    }
    std::stable_sort(row.faces.begin(), row.faces.end(),
                     [](const RowFace& x, const RowFace& y) { return x.box > y.box; });
  };

  // One sample: the face and cell it sees (cell_key's form) and the distance
  // t. `hint` is the index in row.faces found last.
  struct Sample {
    uint64_t key;
    double t;
    int face;
    int64_t i, j;
  };
  // The grey level of a sample's cell; consecutive samples mostly share a
  // cell, so the last one is remembered (the level's hash is not free).
  struct LevelCache {
    uint64_t key = ~uint64_t{0};
    uint8_t grey = 0;
  };
  auto grey_of = [&](const Sample& smp, LevelCache& cache) -> uint8_t {
    if (smp.face < 0) return 0;
    if (smp.key != cache.key) {
      cache.key = smp.key;
      cache.grey = level(smp.face, smp.i, smp.j);
    }
    return cache.grey;
  };
  auto sample = [&](const Row& row, double u, double v, size_t& hint) {
    const RowFace* rf = nullptr;
    if (hint < row.faces.size() && !row.faces[hint].box && u >= row.faces[hint].lo &&
        u <= row.faces[hint].hi) {
      // A room face seen last: still it unless a box face covers u.
      rf = &row.faces[hint];
      for (const RowFace& b : row.faces) {
        if (!b.box) break;
        if (u >= b.lo && u <= b.hi) {
          rf = &b;
          break;
        }
      }
    } else {
      for (size_t i = 0; i < row.faces.size(); ++i) {
        if (u >= row.faces[i].lo && u <= row.faces[i].hi) {
          rf = &row.faces[i];
          hint = i;
          break;
        }
      }
    }
    Sample out{~uint64_t{0}, -1.0, -1, 0, 0};
    if (rf == nullptr) {
      // Between two faces' intervals by rounding: cast the ray.
      const cv::Vec3d d = pose.R * k.ray(u, v);
      int face = -1;
      const double t = intersect(o, d, &face);
      if (face < 0) return out;
      const cv::Vec3d p = o + t * d;
      const Face& f = faces_[static_cast<size_t>(face)];
      return Sample{cell_key(face, p), t, face,
                    static_cast<int64_t>(std::floor((p[f.u_axis] - f.u_min) / f.cell)),
                    static_cast<int64_t>(std::floor((p[f.v_axis] - f.v_min) / f.cell))};
    }
    const double t = rf->c / (rf->Aa + u * rf->Ba);
    const double pu = rf->ou + t * (rf->Au + u * rf->Bu);
    const double pv = rf->ov + t * (rf->Av + u * rf->Bv);
    const int64_t i = floor_int((pu - rf->umin) * rf->inv_cell);
    const int64_t j = floor_int((pv - rf->vmin) * rf->inv_cell);
    out.key = (static_cast<uint64_t>(rf->face) << 48) ^
              (static_cast<uint64_t>(i & 0xFFFFFF) << 24) ^ static_cast<uint64_t>(j & 0xFFFFFF);
    out.t = t;
    out.face = rf->face;
    out.i = i;
    out.j = j;
    return out;
  };

  // The cell seen at every pixel corner: a pixel whose four corners and
  // centre see the same cell of the same face lies inside it (cells are
  // convex planar patches) and takes its grey level; the others average
  // 4 x 4 samples.
  const size_t stride = static_cast<size_t>(k.width) + 1;
  // Every entry is written before it is read: the buffer is the calling
  // thread's, reused frame after frame (a fresh 2.5 MB vector at VGA was
  // zeroed, and its pages faulted in, at every frame).
  // (A reference: the rows' workers name the caller's buffer, not their own.)
  thread_local std::vector<uint64_t> corner_buffer;
  std::vector<uint64_t>& corner_cells = corner_buffer;
  corner_cells.resize(stride * (static_cast<size_t>(k.height) + 1));
  cv::parallel_for_(cv::Range(0, k.height + 1), [&](const cv::Range& rows) {
    Row row;
    for (int y = rows.start; y < rows.end; ++y) {
      const double v = y - 0.5;
      setup(v, row);
      size_t hint = 0;
      for (int x = 0; x <= k.width; ++x)
        corner_cells[static_cast<size_t>(y) * stride + x] = sample(row, x - 0.5, v, hint).key;
    }
  });
  // Rows are independent: parallel, and the result does not depend on the split.
  cv::parallel_for_(cv::Range(0, k.height), [&](const cv::Range& rows) {
    Row centre_row;
    Row sub_rows[n];
    for (int y = rows.start; y < rows.end; ++y) {
      auto* g = grey.ptr<uint8_t>(y);
      auto* z = depth.ptr<uint16_t>(y);
      const uint64_t* above = &corner_cells[static_cast<size_t>(y) * stride];
      const uint64_t* below = above + stride;
      setup(y, centre_row);
      bool subs_ready = false;
      size_t hint = 0, sub_hint[n] = {};
      LevelCache centre_cache, sub_cache[n];
      for (int x = 0; x < k.width; ++x) {
        const Sample c = sample(centre_row, x, y, hint);
        const bool uniform = above[x] == above[x + 1] && above[x] == below[x] &&
                             above[x] == below[x + 1] && c.key == above[x];
        if (uniform) {
          g[x] = grey_of(c, centre_cache);
        } else {
          if (!subs_ready) {
            for (int sy = 0; sy < n; ++sy) setup(y - 0.5 + (sy + 0.5) / n, sub_rows[sy]);
            subs_ready = true;
          }
          int sum = 0;
          for (int sy = 0; sy < n; ++sy) {
            const double sv = y - 0.5 + (sy + 0.5) / n;
            for (int sx = 0; sx < n; ++sx) {
              // Sample centres spread evenly over the pixel's square.
              const Sample sub = sample(sub_rows[sy], x - 0.5 + (sx + 0.5) / n, sv, sub_hint[sy]);
              sum += grey_of(sub, sub_cache[sy]);
            }
          }
          g[x] = static_cast<uint8_t>((sum + n * n / 2) / (n * n));
        }
        z[x] = c.face < 0 ? 0 : depth_units(c.t * kDepthScale);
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
