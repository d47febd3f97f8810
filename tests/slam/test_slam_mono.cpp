// Monocular EKF-SLAM's frame logic (sw/slam/mono_slam.h) on the host,
// against a world of known points: a "correlator" that finds a landmark's
// point where it projects (if inside the landmark's window) and corners at
// the visible points' pixels. Checks the map's rules (the known depth of the
// first landmarks, deletion of landmarks out of view or missed too often,
// at most max_updates observations, the most uncertain first) and that the
// camera is followed with a covariance that stays symmetric positive
// semi-definite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "sw/slam/mono_slam.h"
#include "tests/support/covariance.h"

namespace {

using slam::Vec2;
using slam::Vec3;

const slam::Camera kCamera{525.0, 525.0, 319.5, 239.5};
constexpr int kWidth = 640, kHeight = 480;
constexpr double kPeriod = 1.0 / 30;

// Points on the four walls of a 6 m room, 1.5 m about the eye's height.
struct World {
  std::vector<Vec3> points;
  explicit World(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> along(-2.9, 2.9), up(-1.4, 1.4);
    for (int i = 0; i < 1500; ++i) {
      const double a = along(rng), h = up(rng);
      switch (i % 4) {
        case 0:
          points.push_back(Vec3(3.0, a, h));
          break;
        case 1:
          points.push_back(Vec3(-3.0, a, h));
          break;
        case 2:
          points.push_back(Vec3(a, 3.0, h));
          break;
        default:
          points.push_back(Vec3(a, -3.0, h));
          break;
      }
    }
  }
};

// The camera on a 1 m circle looking outwards, in the filter's convention
// (camera to world; the first pose is the world), the circle in the x-y
// plane of the world and the camera's y axis down.
slam::Rigid world_from_camera(double t, double speed) {
  const double a = speed * t;  // radius 1 m: the angle is the distance
  const Vec3 forward(std::cos(a), std::sin(a), 0), down(0, 0, -1);
  const Vec3 right = down.cross(forward);
  slam::Rigid p;
  p.R.col(0) = right;
  p.R.col(1) = down;
  p.R.col(2) = forward;
  p.t = Vec3(std::cos(a), std::sin(a), 0);
  return p;
}

struct Scene {
  World world{7};
  double speed = 0.3;
  // The first camera is the filter's world.
  slam::Rigid first = world_from_camera(0, speed);
  slam::Rigid truth(double t) const { return first.inverse().after(world_from_camera(t, speed)); }
  // Point i in the camera at time t, or false.
  bool pixel(int i, double t, Vec2* out) const {
    const slam::Rigid camera = world_from_camera(t, speed).inverse();
    const Vec3 c = camera.apply(world.points[i]);
    if (c.z() < 0.1) return false;
    const Vec2 p = kCamera.project(c);
    if (p.x() < 0 || p.y() < 0 || p.x() > kWidth - 1 || p.y() > kHeight - 1) return false;
    *out = Vec2(std::floor(p.x() + 0.5), std::floor(p.y() + 0.5));
    return true;
  }
};

// The descriptor names the point: its index in the first two bytes.
void descriptor_of(int i, uint8_t* d) {
  std::memset(d, 0, slam::kDescriptorBytes);
  d[0] = static_cast<uint8_t>(i);
  d[1] = static_cast<uint8_t>(i >> 8);
}
int point_of(const uint8_t* d) {
  return d[0] | d[1] << 8;
}

struct Frame {
  std::vector<slam::Corner> corners;
  std::vector<std::vector<uint8_t>> descriptors;
};

Frame corners_at(const Scene& s, double t) {
  Frame f;
  for (int i = 0; i < static_cast<int>(s.world.points.size()); ++i) {
    Vec2 p;
    if (!s.pixel(i, t, &p)) continue;
    f.descriptors.emplace_back(slam::kDescriptorBytes);
    descriptor_of(i, f.descriptors.back().data());
    slam::Corner c;
    c.x = static_cast<int>(p.x());
    c.y = static_cast<int>(p.y());
    c.score = static_cast<unsigned>((i * 2654435761u) >> 24);
    f.corners.push_back(c);
  }
  for (size_t k = 0; k < f.corners.size(); ++k) f.corners[k].descriptor = f.descriptors[k].data();
  return f;
}

// The correlator's answer: the landmark's point, where it projects, when
// that is inside the window (distance 0); otherwise no match.
std::vector<slam::Correlation> correlate(const Scene& s, const slam::MonoSlam& m, double t) {
  std::vector<slam::Correlation> out(static_cast<size_t>(m.landmarks()));
  for (int i = 0; i < m.landmarks(); ++i) {
    const slam::SearchWindow& w = m.window(i);
    Vec2 p;
    if (!w.valid() || !s.pixel(point_of(m.descriptor(i)), t, &p)) continue;
    if (p.x() < w.x0 || p.x() > w.x1 || p.y() < w.y0 || p.y() > w.y1) continue;
    out[static_cast<size_t>(i)] = {true, 0, static_cast<int>(p.x()), static_cast<int>(p.y())};
  }
  return out;
}

slam::MonoSlamParams params_for_room() {
  slam::MonoSlamParams p;
  p.known_depth = 2.0;        // the wall the first camera faces
  p.known_depth_sigma = 0.3;  // the wall's points lie 2 to 2.5 m away
  return p;
}

TEST(SlamMono, TheFirstLandmarksAreAtTheKnownDepthAndTheMapFillsToItsSize) {
  Scene s;
  slam::MonoSlamParams p = params_for_room();
  slam::MonoSlam m(kCamera, kWidth, kHeight, p);
  const Frame f = corners_at(s, 0);
  ASSERT_GT(f.corners.size(), 100u);
  EXPECT_EQ(m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size())), 20);
  EXPECT_EQ(m.landmarks(), 20);
  for (int i = 0; i < m.landmarks(); ++i) {
    EXPECT_DOUBLE_EQ(m.filter().landmark_inverse_depth(i), 1.0 / p.known_depth);
    const int k = m.filter().landmark_offset(i) + 5;
    EXPECT_NEAR(std::sqrt(m.filter().covariance()(k, k)), 0.3 / 4.0, 1e-12);
    for (int j = 0; j < i; ++j) {
      Vec2 a, b;
      ASSERT_TRUE(m.filter().observe(i, &a, nullptr) && m.filter().observe(j, &b, nullptr));
      EXPECT_GE((a - b).norm(), p.min_separation);
    }
  }
  // A later landmark takes the wide prior.
  slam::MonoSlam later(kCamera, kWidth, kHeight, p);
  later.add_landmarks(f.corners.data(), 1);
  later.predict(kPeriod);
  later.search_windows();
  later.correct(std::vector<slam::Correlation>(1).data(), nullptr);
  later.add_landmarks(f.corners.data() + 1, static_cast<int>(f.corners.size()) - 1);
  const int k = later.filter().landmark_offset(1) + 5;
  EXPECT_NEAR(std::sqrt(later.filter().covariance()(k, k)), p.inverse_depth_sigma, 1e-9);
}

TEST(SlamMono, NoCornersNoLandmarksAndTheKnownDepthWaitsForTheFirst) {
  Scene s;
  const slam::MonoSlamParams p = params_for_room();
  slam::MonoSlam m(kCamera, kWidth, kHeight, p);
  EXPECT_EQ(m.add_landmarks(nullptr, 0), 0);
  m.predict(kPeriod);
  m.search_windows();
  const slam::FrameResult r = m.correct(nullptr, nullptr);
  EXPECT_EQ(r.searched, 0);
  const Frame f = corners_at(s, kPeriod);
  EXPECT_EQ(m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size())), 20);
  EXPECT_DOUBLE_EQ(m.filter().landmark_inverse_depth(0), 1.0 / p.known_depth);
  const int k = m.filter().landmark_offset(0) + 5;
  EXPECT_NEAR(std::sqrt(m.filter().covariance()(k, k)), 0.3 / 4.0, 1e-12);
}

TEST(SlamMono, AMissedLandmarkGoesAfterMaxMissesAndOneOutOfViewAtOnce) {
  Scene s;
  slam::MonoSlamParams p = params_for_room();
  p.max_landmarks = 3;
  p.max_misses = 2;
  slam::MonoSlam m(kCamera, kWidth, kHeight, p);
  Frame f = corners_at(s, 0);
  std::vector<slam::Corner> central;  // landmarks that stay in view for a while
  for (const slam::Corner& c : f.corners)
    if (c.x > 200 && c.x < 440) central.push_back(c);
  m.add_landmarks(central.data(), static_cast<int>(central.size()));
  ASSERT_EQ(m.landmarks(), 3);
  const uint32_t first = m.landmark_id(0);
  slam::Outcome outcomes[3];
  for (int frame = 1; frame <= 3; ++frame) {
    m.predict(kPeriod);
    m.search_windows();
    std::vector<slam::Correlation> c = correlate(s, m, frame * kPeriod);
    ASSERT_TRUE(c[0].valid);
    c[0].distance = p.max_distance + 1;  // landmark 0 is never matched
    const slam::FrameResult r = m.correct(c.data(), outcomes);
    EXPECT_EQ(outcomes[0], slam::Outcome::kMissed);
    EXPECT_EQ(r.deleted, frame == 3 ? 1 : 0) << frame;  // the third miss in a row
    EXPECT_EQ(m.landmark_id(0) == first, frame < 3);
  }
  EXPECT_EQ(m.landmarks(), 2);
  // A landmark whose window is not valid (left the image) goes unsearched.
  int frame = 3;
  while (m.landmarks() == 2 && frame < 400) {
    ++frame;
    m.predict(kPeriod);
    m.search_windows();
    const bool leaving = !m.window(0).valid();
    const std::vector<slam::Correlation> c = correlate(s, m, frame * kPeriod);
    const slam::FrameResult r = m.correct(c.data(), outcomes);
    if (leaving) {
      EXPECT_EQ(outcomes[0], slam::Outcome::kNotSearched);
      EXPECT_EQ(r.deleted, 1);
    }
  }
  EXPECT_LT(frame, 400);
}

TEST(SlamMono, AtMostMaxUpdatesObservationsTheMostUncertainFirst) {
  Scene s;
  slam::MonoSlamParams p = params_for_room();
  slam::MonoSlam m(kCamera, kWidth, kHeight, p);
  Frame f = corners_at(s, 0);
  m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size()));
  // Ten frames on: new landmarks have joined beside the first ones.
  for (int frame = 1; frame <= 10; ++frame) {
    m.predict(kPeriod);
    m.search_windows();
    const std::vector<slam::Correlation> c = correlate(s, m, frame * kPeriod);
    std::vector<slam::Outcome> outcomes(static_cast<size_t>(m.landmarks()));
    std::vector<double> uncertainty(static_cast<size_t>(m.landmarks()));
    for (int i = 0; i < m.landmarks(); ++i) {
      Vec2 pixel;
      slam::Mat2 S;
      ASSERT_TRUE(m.filter().innovation(i, &pixel, &S));
      uncertainty[static_cast<size_t>(i)] = S.trace();
    }
    const slam::FrameResult r = m.correct(c.data(), outcomes.data());
    EXPECT_EQ(r.used, std::min(r.found, p.max_updates));
    double least_used = 1e300, most_unused = 0;
    for (size_t i = 0; i < outcomes.size(); ++i) {
      if (outcomes[i] == slam::Outcome::kUsed) least_used = std::min(least_used, uncertainty[i]);
      if (outcomes[i] == slam::Outcome::kFound) most_unused = std::max(most_unused, uncertainty[i]);
    }
    EXPECT_GE(least_used, most_unused) << frame;
    f = corners_at(s, frame * kPeriod);
    m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size()));
  }
}

// A match inside the window but outside the n-sigma ellipse (a corner of
// the box) is not taken: gated, a miss.
TEST(SlamMono, AMatchInTheBoxButOutsideTheEllipseIsGated) {
  Scene s;
  const slam::MonoSlamParams p = params_for_room();
  slam::MonoSlam m(kCamera, kWidth, kHeight, p);
  Frame f = corners_at(s, 0);
  m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size()));
  // Twenty frames on, the windows are no longer capped.
  int frame = 1;
  for (; frame <= 20; ++frame) {
    m.predict(kPeriod);
    m.search_windows();
    m.correct(correlate(s, m, frame * kPeriod).data(), nullptr);
    f = corners_at(s, frame * kPeriod);
    m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size()));
  }
  m.predict(kPeriod);
  m.search_windows();
  std::vector<slam::Correlation> c = correlate(s, m, frame * kPeriod);
  int tested = 0;
  for (int i = 0; i < m.landmarks() && !tested; ++i) {
    const slam::SearchWindow& w = m.window(i);
    Vec2 pixel;
    slam::Mat2 S;
    ASSERT_TRUE(m.filter().innovation(i, &pixel, &S));
    const slam::Mat2 inverse = S.inverse();
    // The box corner farthest out in S's metric.
    for (const Vec2& corner :
         {Vec2(w.x0, w.y0), Vec2(w.x1, w.y0), Vec2(w.x0, w.y1), Vec2(w.x1, w.y1)}) {
      const Vec2 d = corner - pixel;
      if (d.dot(inverse * d) <= p.search_sigma * p.search_sigma * 1.2) continue;
      slam::MonoSlam copy = m;
      std::vector<slam::Correlation> moved = c;
      moved[static_cast<size_t>(i)] = {true, 0, static_cast<int>(corner.x()),
                                       static_cast<int>(corner.y())};
      std::vector<slam::Outcome> outcomes(static_cast<size_t>(m.landmarks()));
      copy.correct(moved.data(), outcomes.data());
      EXPECT_EQ(outcomes[static_cast<size_t>(i)], slam::Outcome::kGated);
      // ...while the true match, inside the ellipse, is found.
      slam::MonoSlam other = m;
      other.correct(c.data(), outcomes.data());
      EXPECT_TRUE(outcomes[static_cast<size_t>(i)] == slam::Outcome::kUsed ||
                  outcomes[static_cast<size_t>(i)] == slam::Outcome::kFound);
      ++tested;
      break;
    }
  }
  EXPECT_EQ(tested, 1);
}

// With a looser linearity threshold landmarks become points, and the run
// stays on the truth and healthy all the same.
TEST(SlamMono, LandmarksBecomePointsBelowTheLinearityThreshold) {
  Scene s;
  slam::MonoSlamParams p = params_for_room();
  p.linearity_threshold = 1.0;
  slam::MonoSlam m(kCamera, kWidth, kHeight, p);
  Frame f = corners_at(s, 0);
  m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size()));
  int converted = 0, unhealthy = 0;
  double sum2 = 0;
  for (int frame = 1; frame < 150; ++frame) {
    const double t = frame * kPeriod;
    m.predict(kPeriod);
    m.search_windows();
    const std::vector<slam::Correlation> c = correlate(s, m, t);
    const slam::FrameResult r = m.correct(c.data(), nullptr);
    converted += r.converted;
    if (!test::covariance_problem(m.filter().covariance()).empty()) ++unhealthy;
    for (int i = 0; i < m.landmarks(); ++i) {
      if (m.filter().is_point(i)) {
        EXPECT_EQ(m.filter().landmark_states(i), 3);
      }
    }
    f = corners_at(s, t);
    m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size()));
    sum2 += (m.pose().t - s.truth(t).t).squaredNorm();
  }
  EXPECT_GT(converted, 5);
  EXPECT_EQ(unhealthy, 0);
  EXPECT_LT(std::sqrt(sum2 / 149), 0.03);
}

// 300 frames (10 s, 3 m along the circle, half a turn): the landmarks come
// and go as the camera turns; the estimate stays on the truth (the first
// landmarks' depth is known to 15 %, so the scale is right to about that).
TEST(SlamMono, FollowsTheCircleFor300FramesWithAHealthyCovariance) {
  Scene s;
  const slam::MonoSlamParams p = params_for_room();
  slam::MonoSlam m(kCamera, kWidth, kHeight, p);
  Frame f = corners_at(s, 0);
  m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size()));
  double worst = 0, sum2 = 0;
  int deleted = 0, converted = 0, unhealthy = 0, out_of_view = 0;
  slam::Outcome outcomes[slam::kMaxLandmarks];
  for (int frame = 1; frame < 300; ++frame) {
    const double t = frame * kPeriod;
    m.predict(kPeriod);
    m.search_windows();
    const std::vector<slam::Correlation> c = correlate(s, m, t);
    int not_searched = 0;
    for (int i = 0; i < m.landmarks(); ++i) not_searched += m.window(i).valid() ? 0 : 1;
    const int before = m.landmarks();
    const slam::FrameResult r = m.correct(c.data(), outcomes);
    EXPECT_FALSE(r.update_refused) << frame;
    // A landmark without a window (out of the image) is deleted unsearched.
    for (int i = 0; i < before; ++i)
      if (outcomes[i] == slam::Outcome::kNotSearched) ++out_of_view;
    EXPECT_GE(r.deleted, not_searched);
    EXPECT_EQ(r.searched, before - not_searched);
    deleted += r.deleted;
    converted += r.converted;
    f = corners_at(s, t);
    m.add_landmarks(f.corners.data(), static_cast<int>(f.corners.size()));
    if (!test::covariance_problem(m.filter().covariance()).empty()) ++unhealthy;
    const double e = (m.pose().t - s.truth(t).t).norm();
    worst = std::max(worst, e);
    sum2 += e * e;
  }
  EXPECT_EQ(unhealthy, 0);
  EXPECT_GT(deleted, 20);  // the view turned by 170 degrees
  EXPECT_GT(out_of_view, 10);
  EXPECT_EQ(converted, 0);  // at Civera's 0.1: depths this uncertain stay inverse
  const double rmse = std::sqrt(sum2 / 299);
  EXPECT_LT(rmse, 0.02 * 3.0) << "worst " << worst;
  std::printf("300 frames: position RMSE %.4f m, worst %.4f m, %d deleted, %d converted\n", rmse,
              worst, deleted, converted);
}

}  // namespace
