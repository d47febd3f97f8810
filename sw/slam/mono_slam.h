// Monocular EKF-SLAM with active search (seed 001), one frame at a time,
// with the filter in ekf.h and the windows in active_search.h. The app
// (sw/apps/slam_ekf) does the I/O: it asks for the windows, has them
// searched (the correlator IP or the CPU, the same results), and hands back
// the results with the frame's FAST corners. The same code runs on the host
// (tests replay an ISS run's corners and correlations through it).
//
// Per frame:
//   predict(dt)  the constant-velocity prediction
//   search_windows()  each landmark's predicted pixel, innovation
//                covariance S and search window (the n-sigma box, capped;
//                none once the prediction is within `border` of the edge:
//                a window cut by the edge still has a best pixel, a false
//                match that drags the filter along)
//   correct()    each searched landmark's best match: found when under the
//                Hamming threshold and inside the n-sigma ellipse; the
//                update with at most max_updates of them, the most uncertain
//                first (largest trace of S: what MonoSLAM measures first);
//                landmarks out of the image deleted, those missed more than
//                max_misses times in a row deleted; inverse-depth landmarks
//                whose linearity index fell below the threshold become
//                points
//   add_landmarks()  new landmarks at the strongest FAST corners away from
//                the others until the map holds max_landmarks.
// The first landmarks (the first frame's) come at known_depth (MonoSLAM's known target:
// the rule that gives the map its scale); later ones at the same depth with
// the wide inverse_depth_sigma.
#pragma once

#include <cstdint>

#include "active_search.h"
#include "ekf.h"

namespace slam {

constexpr int kDescriptorBytes = 16;  // BRIEF, 128 bits

struct MonoSlamParams {
  EkfParams filter;
  int max_landmarks = 20;      // the short-term map (at most kMaxLandmarks)
  int max_updates = 6;         // observations per update
  double search_sigma = 3.0;   // the window and the gate: n sigma of the innovation
  int max_window_half = 24;    // pixels each way at most
  unsigned max_distance = 20;  // Hamming distance (of 128) of a match
  int max_misses = 2;          // failed searches in a row a landmark survives
  int min_separation = 20;     // pixels between a new landmark and any other
  int border = 8;            // pixels: no new landmark nearer the image's edge, none searched there
  double known_depth = 2.0;  // metres: the first frame's landmarks (the scale)
  double known_depth_sigma = 0.2;    // metres
  double inverse_depth_sigma = 0.5;  // 1/m: later landmarks' prior (around 1 / known_depth)
  double linearity_threshold = 0.1;  // Civera's: below it an inverse-depth landmark is a point
  // The start's motion: at rest, within these 1-sigma (m/s, rad/s).
  double initial_velocity_sigma = 0.5;
  double initial_angular_velocity_sigma = 0.5;
};

struct Corner {
  int x = 0, y = 0;
  unsigned score = 0;
  const uint8_t* descriptor = nullptr;  // kDescriptorBytes
};

struct Correlation {
  bool valid = false;
  unsigned distance = 0;
  int x = 0, y = 0;
};

// What became of a landmark in correct().
enum class Outcome : uint8_t {
  kNotSearched,  // its window was not valid (outside the image, behind the camera): deleted
  kUsed,         // found, and one of the update's observations
  kFound,        // found, not used (more than max_updates found)
  kMissed,       // no match under the threshold
  kGated,        // a match outside the n-sigma ellipse
};

struct FrameResult {
  int searched = 0, found = 0, used = 0;  // landmarks
  int deleted = 0, converted = 0;
  bool update_refused = false;  // S was not positive definite: no update this frame
};

class MonoSlam {
 public:
  MonoSlam(const Camera& camera, int width, int height, const MonoSlamParams& params);

  // The filter dt seconds on.
  void predict(double dt);
  // The landmarks' windows (and gates) at the filter's time.
  void search_windows();

  int landmarks() const { return ekf_.landmarks(); }
  const SearchWindow& window(int landmark) const { return window_[landmark]; }
  const Vec2& predicted(int landmark) const { return predicted_[landmark]; }
  const uint8_t* descriptor(int landmark) const { return descriptor_[landmark]; }
  uint32_t landmark_id(int landmark) const { return id_[landmark]; }

  // The frame's results, one per landmark (those of landmarks without a
  // valid window are not read): the update, deletion, conversion to points.
  // The outcome of each landmark as it was before the call goes to
  // `outcomes` (may be null; landmarks() entries).
  FrameResult correct(const Correlation* results, Outcome* outcomes);
  // Then new landmarks from the frame's FAST corners (any order); the first
  // the map ever has at the known depth. Returns how many.
  int add_landmarks(const Corner* corners, int count);

  Rigid pose() const { return ekf_.pose(); }
  const Ekf& filter() const { return ekf_; }
  int frames() const { return frames_; }

 private:
  Camera camera_;
  int width_, height_;
  MonoSlamParams params_;
  Ekf ekf_;
  int frames_ = 0;
  uint32_t next_id_ = 0;
  uint32_t id_[kMaxLandmarks] = {};
  int misses_[kMaxLandmarks] = {};
  uint8_t descriptor_[kMaxLandmarks][kDescriptorBytes] = {};
  Vec2 predicted_[kMaxLandmarks];
  Mat2 innovation_[kMaxLandmarks];
  SearchWindow window_[kMaxLandmarks];
};

}  // namespace slam
