// Sim control's PARAM words from the table in vp/periph/simctrl/regs.h: each
// row's key packed at its index, converted as the row says, doubles in two
// words; the firmware's layout fixed by the table's order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "vp/periph/simctrl/parameters.h"
#include "vp/scenario/scenario.h"

namespace {
double double_at(const std::array<uint32_t, SIMCTRL_PARAMS>& p, unsigned low) {
  const uint64_t bits = uint64_t{p.at(low)} | uint64_t{p.at(low + 1)} << 32;
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}
}  // namespace

TEST(SimctrlParameters, EachRowsKeyIsPackedAtItsIndexAsItsRowConvertsIt) {
  vp::Scenario s;
  s.software.track.max_tracks = 7;
  s.software.track.drop_late_frames = false;
  s.software.slam.drop_late_frames = true;
  s.software.hoofr.ratio = 0.75;
  s.software.frontend.keyframe_rotation_deg = 60;
  s.software.slam.pixel_sigma = 1.25;
  s.software.compute.rounds = 4000000000u;
  const auto p = vp::simctrl_parameters(s);
  EXPECT_EQ(p[SIMCTRL_PARAM_MAX_TRACKS], 7u);
  EXPECT_EQ(p[SIMCTRL_PARAM_DROP_LATE_FRAMES], 0u);
  EXPECT_EQ(p[SIMCTRL_PARAM_SLAM_DROP_LATE_FRAMES], 1u);
  EXPECT_EQ(p[SIMCTRL_PARAM_HOOFR_RATIO_PERCENT], 75u);
  EXPECT_EQ(double_at(p, SIMCTRL_PARAM_FRONTEND_KEYFRAME_COS_LO), std::cos(60 * M_PI / 180.0));
  EXPECT_EQ(double_at(p, SIMCTRL_PARAM_SLAM_PIXEL_SIGMA_LO), 1.25);
  EXPECT_EQ(p[SIMCTRL_PARAM_COMPUTE_ROUNDS], 4000000000u);
  EXPECT_EQ(double_at(p, SIMCTRL_PARAM_FRONTEND_INLIER_PIXELS_LO),
            s.software.frontend.inlier_pixels);
}

TEST(SimctrlParameters, ThePercentIsRoundedNotCut) {
  vp::Scenario s;
  s.software.hoofr.ratio = 0.29;  // x 100 is 28.999999999999996 in binary
  EXPECT_EQ(vp::simctrl_parameters(s)[SIMCTRL_PARAM_HOOFR_RATIO_PERCENT], 29u);
}

// The firmware's layout: a word a U32 row, two a F64 row, in the table's order.
static_assert(SIMCTRL_PARAM_MAX_TRACKS == 0, "layout");
static_assert(SIMCTRL_PARAM_FRONTEND_INLIER_PIXELS_LO == 10, "layout");
static_assert(SIMCTRL_PARAM_FRONTEND_KEYFRAME_METRES_LO == 12, "layout");
static_assert(SIMCTRL_PARAM_FRONTEND_DROP_LATE_FRAMES == 18, "layout");
static_assert(SIMCTRL_PARAM_SLAM_MAX_LANDMARKS == 26, "layout");
static_assert(SIMCTRL_PARAM_SLAM_SEARCH_SIGMA_LO == 34, "layout");
static_assert(SIMCTRL_PARAM_COMPUTE_ROUNDS == 50, "layout");
static_assert(SIMCTRL_PARAMS == 51, "layout");
