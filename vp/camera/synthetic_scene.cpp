#include "synthetic_scene.h"

#include <cmath>
#include <cstring>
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
  return pack_cell(face, i, j);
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
  double c;       // p - o_a
  double Aa, Ba, Au, Bu, Av, Bv, ou, ov;
  double umin, vmin, cell, inv_cell;
};

// floor() of a value well inside int64's range, without a libm call.
inline int64_t floor_int(double x) {
  const auto i = static_cast<int64_t>(x);
  return i - (x < static_cast<double>(i));
}

// A row's faces, the box's first: a sample takes the first whose interval
// holds its u (the box is nearer than any room face it overlaps).
struct Row {
  double v = 0;
  std::vector<RowFace> faces;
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

// One sample: the face and cell it sees (cell_key's form), the distance t,
// and for a sample found from a face's interval (rf >= 0: its index in
// Row::faces) the cell coordinates before flooring and the ray's component
// along the face's normal, which say how far it is from its cell's edges.
struct Sample {
  uint64_t key = ~uint64_t{0};
  double t = -1.0;
  int face = -1;
  int64_t i = 0, j = 0;
  int rf = -1;
  double gi = 0, gj = 0, den = 0, den_scale = 0;
};

// A run of samples of a row that see one cell through one face: samples
// start .. (the next run's start - 1). `t` is the distance of a sample cast
// by ray (rf < 0: a run of one).
struct Run {
  int start;
  int rf;
  int face;
  uint64_t key;
  uint8_t grey;
  double t;
};

// A row's runs with consecutive runs of one cell taken together (a sample
// cast by ray opens a run of its own).
struct KeyRuns {
  KeyRuns(const std::vector<Run>& runs, int count) : runs_(runs), count_(count) {
    if (!done()) load();
  }
  bool done() const { return at_ >= runs_.size(); }
  void advance() {
    at_ = next_;
    if (!done()) load();
  }
  int start = 0, end = 0;  // samples start .. end - 1
  uint64_t key = 0;
  uint8_t grey = 0;

 private:
  void load() {
    start = runs_[at_].start;
    key = runs_[at_].key;
    grey = runs_[at_].grey;
    next_ = at_ + 1;
    while (next_ < runs_.size() && runs_[next_].key == key) ++next_;
    end = next_ < runs_.size() ? runs_[next_].start : count_;
  }
  const std::vector<Run>& runs_;
  int count_;
  size_t at_ = 0, next_ = 0;
};

// The run of a row's runs that holds sample x, for x that never decrease.
class RunCursor {
 public:
  explicit RunCursor(const std::vector<Run>& runs) : runs_(runs) {}
  const Run& at(int x) {
    while (at_ + 1 < runs_.size() && runs_[at_ + 1].start <= x) ++at_;
    return runs_[at_];
  }

 private:
  const std::vector<Run>& runs_;
  size_t at_ = 0;
};

// Cell-coordinate margin that proves a run: if a face's cell coordinates at
// two samples both lie at least this far inside one cell, every sample
// between them lies in that cell, because along a row a coordinate is a
// Moebius function of u (monotone where the plane is not parallel to the ray)
// and the rounding error of its evaluation is below 1e-9 cells once the
// ray's normal component keeps kGrazing of its terms' size (checked too).
constexpr double kCellMargin = 1e-6;
constexpr double kGrazing = 1e-3;

}  // namespace

void SyntheticScene::render(const Pose& pose, const PinholeIntrinsics& k, cv::Mat& grey,
                            cv::Mat& depth) const {
  render_with(Sampling::kRuns, pose, k, grey, &depth);
}

void SyntheticScene::render_grey(const Pose& pose, const PinholeIntrinsics& k,
                                 cv::Mat& grey) const {
  render_with(Sampling::kRuns, pose, k, grey, nullptr);
}

void SyntheticScene::render_with(Sampling sampling, const Pose& pose, const PinholeIntrinsics& k,
                                 cv::Mat& grey, cv::Mat* depth) const {
  const bool every_sample = sampling == Sampling::kEverySample;
  const bool guided = sampling == Sampling::kRuns;
  grey.create(k.height, k.width, CV_8UC1);
  if (depth) depth->create(k.height, k.width, CV_16UC1);
  constexpr int n = kSamplesPerAxis;
  const cv::Vec3d o = pose.t;
  const cv::Vec3d B = pose.R * cv::Vec3d(1.0 / k.fx, 0, 0);
  const double u_first = -0.5, u_last = k.width - 0.5;
  const size_t box_from = faces_.size() > 6 ? 6 : faces_.size();

  // The faces row v sees, each with its interval of u.
  auto setup = [&](double v, Row& row) {
    row.v = v;
    row.faces.clear();
    const cv::Vec3d A = pose.R * cv::Vec3d(-k.cx / k.fx, (v - k.cy) / k.fy, 1.0);
    // The box's faces first, then the room's.
    for (size_t pass = 0; pass < 2; ++pass) {
      const size_t from = pass == 0 ? box_from : 0, to = pass == 0 ? faces_.size() : box_from;
      for (size_t i = from; i < to; ++i) {
        const Face& f = faces_[i];
        RowFace r;
        r.face = static_cast<int>(i);
        const int a = f.axis, ua = f.u_axis, va = f.v_axis;
        r.c = f.position - o[a];
        if (r.c * f.facing >= 0) continue;  // the camera is behind the face's plane
        r.Aa = A[a], r.Ba = B[a], r.Au = A[ua], r.Bu = B[ua], r.Av = A[va], r.Bv = B[va];
        r.ou = o[ua], r.ov = o[va];
        r.umin = f.u_min, r.vmin = f.v_min, r.cell = f.cell, r.inv_cell = 1.0 / f.cell;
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
    }
  };

  // One sample of a row: the first face whose interval holds u, intersected
  // with its plane; a sample between two intervals by rounding casts its ray.
  auto sample = [&](const Row& row, double u) {
    Sample out;
    for (size_t r = 0; r < row.faces.size(); ++r) {
      const RowFace& rf = row.faces[r];
      if (u < rf.lo || u > rf.hi) continue;
      out.den = rf.Aa + u * rf.Ba;
      out.t = rf.c / out.den;
      const double pu = rf.ou + out.t * (rf.Au + u * rf.Bu);
      const double pv = rf.ov + out.t * (rf.Av + u * rf.Bv);
      out.gi = (pu - rf.umin) * rf.inv_cell;
      out.gj = (pv - rf.vmin) * rf.inv_cell;
      out.i = floor_int(out.gi);
      out.j = floor_int(out.gj);
      out.key = pack_cell(rf.face, out.i, out.j);
      out.face = rf.face;
      out.rf = static_cast<int>(r);
      out.den_scale = std::abs(rf.Aa) + std::abs(u * rf.Ba);
      return out;
    }
    const cv::Vec3d d = pose.R * k.ray(u, row.v);
    int face = -1;
    const double t = intersect(o, d, &face);
    if (face < 0) return out;
    const cv::Vec3d p = o + t * d;
    const Face& f = faces_[static_cast<size_t>(face)];
    out.t = t;
    out.face = face;
    out.i = static_cast<int64_t>(std::floor((p[f.u_axis] - f.u_min) / f.cell));
    out.j = static_cast<int64_t>(std::floor((p[f.v_axis] - f.v_min) / f.cell));
    out.key = pack_cell(face, out.i, out.j);  // cell_key(face, p)
    return out;
  };

  // Whether every sample strictly between a (at ua) and b (at ub) sees what
  // they see, without evaluating it: one face's interval holds both and no
  // face before it in the row's order reaches between them (so each takes
  // that face), the ray's normal component keeps its sign (t has no pole)
  // and both lie kCellMargin inside the same cell.
  auto one_run = [&](const Row& row, const Sample& a, double ua, const Sample& b, double ub) {
    if (a.rf < 0 || a.rf != b.rf || a.key != b.key) return false;
    if (!(a.den * b.den > 0)) return false;
    if (std::abs(a.den) < kGrazing * a.den_scale || std::abs(b.den) < kGrazing * b.den_scale)
      return false;
    auto inside = [](double g, int64_t m) {
      const double frac = g - static_cast<double>(m);
      return frac >= kCellMargin && frac <= 1.0 - kCellMargin;
    };
    if (!inside(a.gi, a.i) || !inside(b.gi, b.i) || !inside(a.gj, a.j) || !inside(b.gj, b.j))
      return false;
    for (int r = 0; r < a.rf; ++r) {
      const RowFace& other = row.faces[static_cast<size_t>(r)];
      if (other.lo <= ub && other.hi >= ua) return false;
    }
    return true;
  };

  // Where the ray from u leaves the cell sample `a` sees: the first u beyond
  // `ua` where an in-plane coordinate reaches one of the cell's edges
  // (o_U + c (A_U + u B_U) / (A_a + u B_a) = P is linear in u), the face's
  // interval ends or an earlier face's begins. Only a guess where to look
  // next: one_run() proves what is skipped.
  auto exit_of = [&](const Row& row, const Sample& a, double ua) {
    const RowFace& rf = row.faces[static_cast<size_t>(a.rf)];
    double best = rf.hi;
    auto crossing = [&](double q, double Ax, double Bx) {
      const double u = (q * rf.Aa - rf.c * Ax) / (rf.c * Bx - q * rf.Ba);
      if (u > ua && u < best) best = u;
    };
    const double u0 = rf.umin + static_cast<double>(a.i) * rf.cell - rf.ou;
    const double v0 = rf.vmin + static_cast<double>(a.j) * rf.cell - rf.ov;
    crossing(u0, rf.Au, rf.Bu);
    crossing(u0 + rf.cell, rf.Au, rf.Bu);
    crossing(v0, rf.Av, rf.Bv);
    crossing(v0 + rf.cell, rf.Av, rf.Bv);
    for (int r = 0; r < a.rf; ++r) {
      const double lo = row.faces[static_cast<size_t>(r)].lo;
      if (lo > ua && lo < best) best = lo;
    }
    return best;
  };

  // The face every sample in [u0, u1] takes, if one does: its interval holds
  // both ends and no face before it reaches between them (else -1).
  auto one_face = [&](const Row& row, double u0, double u1) {
    for (size_t r = 0; r < row.faces.size(); ++r) {
      const RowFace& rf = row.faces[r];
      if (rf.lo <= u1 && rf.hi >= u0) return rf.lo <= u0 && rf.hi >= u1 ? static_cast<int>(r) : -1;
    }
    return -1;
  };

  // The runs of the row's samples 0 .. count - 1 at u = index * step + offset
  // (exact: every u is a multiple of 1/8, step 1 or 1/n). It skips to the
  // last sample before where the cell is expected to end, proves the skip
  // with one_run() (halving it when that fails) and evaluates the sample
  // after it with it (the two are independent: their latencies overlap), so
  // a cell edge costs about two samples. Unguided, it tries the longest skip
  // `reach` allows; every_sample evaluates all.
  auto find_runs = [&](const Row& row, int count, double step, double offset,
                       std::vector<Run>& runs) {
    runs.clear();
    const double inv_step = 1.0 / step;  // exact: step is a power of two
    auto u_of = [&](int index) { return index * step + offset; };
    auto open = [&](int start, const Sample& s) {
      const uint8_t level_seen = s.face < 0 ? 0 : level(s.face, s.i, s.j);
      runs.push_back({start, s.rf, s.face, s.key, level_seen, s.t});
    };
    Sample a = sample(row, u_of(0));
    int at = 0;
    open(0, a);
    int reach = count;  // the longest skip worth trying next
    // Sample `b` at index `at + 1`: it continues a's run or opens one.
    auto step_to = [&](const Sample& b) {
      ++at;
      if (b.rf < 0 || b.rf != a.rf || b.key != a.key) {
        open(at, b);
        reach = count;  // a new cell: its own exit says how far to look
      }
      a = b;
    };
    while (at < count - 1) {
      int to = at + 1;
      if (!every_sample && !guided) {
        to = std::min(at + reach, count - 1);
      } else if (guided && a.rf >= 0) {
        // The last sample before the expected exit, as an index in (at, at + reach].
        const double exit_index = (exit_of(row, a, u_of(at)) - offset) * inv_step;
        const int limit = std::min(at + reach, count - 1);
        if (exit_index > at + 2) {  // false for NaN
          const double clamped = std::min(exit_index, static_cast<double>(limit) + 1.0);
          const auto whole = static_cast<int>(clamped);
          to = whole - (static_cast<double>(whole) >= clamped);  // ceil(clamped) - 1
        }
      }
      while (to > at + 1) {
        const Sample b = sample(row, u_of(to));
        const bool has_next = to + 1 < count;
        const Sample after = has_next ? sample(row, u_of(to + 1)) : Sample{};
        if (one_run(row, a, u_of(at), b, u_of(to))) {
          reach = std::max(reach, 2 * (to - at));
          at = to - 1;
          step_to(b);
          if (has_next) step_to(after);
          to = 0;  // done
          break;
        }
        reach = (to - at) / 2;
        to = at + reach;
      }
      if (to == at + 1) step_to(sample(row, u_of(to)));
    }
  };

  // The cell seen at every pixel corner: a pixel whose four corners and
  // centre see the same cell of the same face lies inside it (cells are
  // convex planar patches) and takes its grey level; the others average
  // 4 x 4 samples.
  // Each corner row's runs, in a buffer the calling thread reuses frame after
  // frame (a reference: the rows' workers name the caller's, not their own).
  thread_local std::vector<std::vector<Run>> corner_run_buffer;
  std::vector<std::vector<Run>>& corner_runs = corner_run_buffer;
  corner_runs.resize(static_cast<size_t>(k.height) + 1);
  cv::parallel_for_(cv::Range(0, k.height + 1), [&](const cv::Range& rows) {
    Row row;
    for (int y = rows.start; y < rows.end; ++y) {
      setup(y - 0.5, row);
      find_runs(row, k.width + 1, 1.0, -0.5, corner_runs[static_cast<size_t>(y)]);
    }
  });
  // Rows are independent: parallel, and the result does not depend on the split.
  cv::parallel_for_(cv::Range(0, k.height), [&](const cv::Range& rows) {
    Row centre_row;
    Row sub_rows[n];
    std::vector<Run> centre_runs;
    for (int y = rows.start; y < rows.end; ++y) {
      auto* g = grey.ptr<uint8_t>(y);
      uint16_t* z = depth ? depth->ptr<uint16_t>(y) : nullptr;
      setup(y, centre_row);
      find_runs(centre_row, k.width, 1.0, 0.0, centre_runs);
      // Depth, run by run of the centre row.
      for (size_t r = 0; z != nullptr && r < centre_runs.size(); ++r) {
        const Run& run = centre_runs[r];
        const int end = r + 1 < centre_runs.size() ? centre_runs[r + 1].start : k.width;
        if (run.face < 0) {
          std::fill(z + run.start, z + end, uint16_t{0});
        } else if (run.rf < 0) {
          z[run.start] = depth_units(run.t * kDepthScale);
        } else {
          // The centre ray is R (u, v, 1): its camera-frame z is t itself.
          // depth_units() without its branch for negatives (it vectorises),
          // redone with it if the run has one.
          const RowFace& rf = centre_row.faces[static_cast<size_t>(run.rf)];
          const double c = rf.c, Aa = rf.Aa, Ba = rf.Ba;
          bool all_nonnegative = true;
          for (int x = run.start; x < end; ++x) {
            const double units = c / (Aa + x * Ba) * kDepthScale;
            all_nonnegative &= units >= 0.0;
            z[x] = depth_units_of_nonnegative(units);
          }
          if (!all_nonnegative)
            for (int x = run.start; x < end; ++x)
              z[x] = depth_units(c / (Aa + x * Ba) * kDepthScale);
        }
      }
      bool subs_ready = false;
      // The run holding each sample an edge pixel needs: edge pixels come in
      // increasing x, so each row's cursor only moves forward.
      RunCursor centre_at(centre_runs), above_at(corner_runs[static_cast<size_t>(y)]),
          below_at(corner_runs[static_cast<size_t>(y) + 1]);
      // A pixel off its cell's interior: 4 x 4 samples.
      auto edge_pixel = [&](int x) {
        const Run& centre_run = centre_at.at(x);
        const Run& above_left = above_at.at(x);
        const Run& above_right = above_at.at(x + 1);
        const Run& below_left = below_at.at(x);
        const Run& below_right = below_at.at(x + 1);
        const uint64_t key = centre_run.key;
        if (!subs_ready) {
          for (int sy = 0; sy < n; ++sy) setup(y - 0.5 + (sy + 0.5) / n, sub_rows[sy]);
          subs_ready = true;
        }
        // The grey level a sample sees: nearly always the level of a cell
        // one of the pixel's corners or its centre sees (the level's hash is
        // not free).
        const uint64_t seen_keys[5] = {key, above_left.key, above_right.key, below_left.key,
                                       below_right.key};
        const uint8_t seen_greys[5] = {centre_run.grey, above_left.grey, above_right.grey,
                                       below_left.grey, below_right.grey};
        auto grey_seen = [&](uint64_t cell, int face, int64_t i, int64_t j) -> int {
          for (int c = 0; c < 5; ++c)
            if (cell == seen_keys[c]) return seen_greys[c];
          return face < 0 ? 0 : level(face, i, j);
        };
        // Sample centres spread evenly over the pixel's square.
        int sum = 0;
        for (int sy = 0; sy < n; ++sy) {
          const Row& row = sub_rows[sy];
          double u[n];
          for (int sx = 0; sx < n; ++sx) u[sx] = x - 0.5 + (sx + 0.5) / n;
          const int r = every_sample ? -1 : one_face(row, u[0], u[n - 1]);
          if (r < 0) {
            for (int sx = 0; sx < n; ++sx) {
              const Sample smp = sample(row, u[sx]);
              sum += grey_seen(smp.key, smp.face, smp.i, smp.j);
            }
            continue;
          }
          // One face takes the sub-row's n samples: its plane intersections
          // side by side (they vectorise), as sample() computes each.
          const RowFace& rf = row.faces[static_cast<size_t>(r)];
          double gi[n], gj[n];
          for (int sx = 0; sx < n; ++sx) {
            const double t = rf.c / (rf.Aa + u[sx] * rf.Ba);
            gi[sx] = (rf.ou + t * (rf.Au + u[sx] * rf.Bu) - rf.umin) * rf.inv_cell;
            gj[sx] = (rf.ov + t * (rf.Av + u[sx] * rf.Bv) - rf.vmin) * rf.inv_cell;
          }
          for (int sx = 0; sx < n; ++sx) {
            const int64_t i = floor_int(gi[sx]), j = floor_int(gj[sx]);
            sum += grey_seen(pack_cell(rf.face, i, j), rf.face, i, j);
          }
        }
        g[x] = static_cast<uint8_t>((sum + n * n / 2) / (n * n));
      };
      // The pixels whose four corners and centre see one cell: where a run
      // of equal cells of the corner row above (pixels start .. end - 2: both
      // corners in it), one of the corner row below and one of the centre row
      // overlap with the same cell. The rest are edge pixels.
      KeyRuns up(corner_runs[static_cast<size_t>(y)], k.width + 1);
      KeyRuns down(corner_runs[static_cast<size_t>(y) + 1], k.width + 1);
      KeyRuns centre(centre_runs, k.width);
      int x = 0;  // the first pixel not drawn
      while (!up.done() && !down.done() && !centre.done()) {
        const int up_end = up.end - 1, down_end = down.end - 1, centre_end = centre.end;
        const int lo = std::max({up.start, down.start, centre.start});
        const int hi = std::min({up_end, down_end, centre_end});
        if (lo < hi && up.key == down.key && up.key == centre.key) {
          for (; x < lo; ++x) edge_pixel(x);
          std::memset(g + lo, centre.grey, static_cast<size_t>(hi - lo));
          x = hi;
        }
        if (up_end == hi) up.advance();
        if (down_end == hi) down.advance();
        if (centre_end == hi) centre.advance();
      }
      for (; x < k.width; ++x) edge_pixel(x);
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
