// Active search windows (sw/slam/active_search.h): the n-sigma ellipse's
// bounding box, capped, clipped, refused when it leaves the image.
#include <gtest/gtest.h>

#include <cmath>

#include "sw/slam/active_search.h"

namespace {

using slam::Mat2;
using slam::Vec2;

TEST(SlamActiveSearch, TheWindowBoundsTheEllipse) {
  // sigma 4 px in x, 2 px in y, 3 sigma: +-12 by +-6 around (100.5, 50.25).
  Mat2 S;
  S << 16, 0, 0, 4;
  const slam::SearchWindow w = slam::search_window(Vec2(100.5, 50.25), S, 3, 640, 480, 100);
  EXPECT_EQ(w.x0, 88);   // floor(88.5)
  EXPECT_EQ(w.x1, 113);  // ceil(112.5)
  EXPECT_EQ(w.y0, 44);   // floor(44.25)
  EXPECT_EQ(w.y1, 57);   // ceil(56.25)
  // A correlated S: every point of the ellipse's boundary lies inside.
  S << 25, 12, 12, 9;
  const Vec2 c(300, 200);
  const slam::SearchWindow v = slam::search_window(c, S, 3, 640, 480, 100);
  const Eigen::LLT<Mat2> llt(S);
  const Mat2 L = llt.matrixL();
  bool touches_x = false;
  for (int k = 0; k < 3600; ++k) {
    const double a = k * M_PI / 1800;
    const Vec2 p = c + 3 * L * Vec2(std::cos(a), std::sin(a));
    EXPECT_GE(p.x(), v.x0);
    EXPECT_LE(p.x(), v.x1);
    EXPECT_GE(p.y(), v.y0);
    EXPECT_LE(p.y(), v.y1);
    touches_x = touches_x || p.x() > v.x1 - 1;
  }
  EXPECT_TRUE(touches_x);  // the box is the tightest whole-pixel one
}

TEST(SlamActiveSearch, AnUncertainLandmarksWindowIsCappedAndClipped) {
  Mat2 S;
  S << 1e6, 0, 0, 1e6;
  const slam::SearchWindow w = slam::search_window(Vec2(10, 470), S, 3, 640, 480, 40);
  EXPECT_EQ(w.x0, 0);   // clipped at the left edge
  EXPECT_EQ(w.x1, 50);  // capped at 40 px
  EXPECT_EQ(w.y0, 430);
  EXPECT_EQ(w.y1, 479);  // clipped at the bottom
}

TEST(SlamActiveSearch, AWindowThatLeavesTheImageIsNotValid) {
  Mat2 S;
  S << 4, 0, 0, 4;
  EXPECT_FALSE(slam::search_window(Vec2(-20, 100), S, 3, 640, 480, 40).valid());
  EXPECT_FALSE(slam::search_window(Vec2(700, 100), S, 3, 640, 480, 40).valid());
  EXPECT_FALSE(slam::search_window(Vec2(300, 1e12), S, 3, 640, 480, 40).valid());
  EXPECT_FALSE(slam::search_window(Vec2(NAN, 100), S, 3, 640, 480, 40).valid());
  EXPECT_TRUE(slam::search_window(Vec2(-5, 100), S, 3, 640, 480, 40).valid());  // partly in
}

}  // namespace
