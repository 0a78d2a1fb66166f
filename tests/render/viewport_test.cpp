// Zoom and the pane (viewport.hpp): the centre/width window, the aspect, pixel orientation
// (y down), and lines projected, zoomed and clipped to the pane.
//
// The hand cases use numbers that are exact in binary (widths and centres that make
// px_per_m an integer, points on a quarter-metre grid), so they are compared exactly;
// where a projection with π/2 is involved, cos(π/2) = 6.1e-17 leaves a residue of that
// order times the coordinates (<= 12 m here) times px_per_m (100): 1e-12 px covers it.
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "kinelab/render/viewport.hpp"

namespace kr = kinelab::render;

namespace {

constexpr double kPx = 1e-12;

void expect_px(const Eigen::Vector2d& got, double x, double y, double tol = 0.0) {
  EXPECT_NEAR(got.x(), x, tol) << got.transpose();
  EXPECT_NEAR(got.y(), y, tol) << got.transpose();
}

}  // namespace

// Window centred at (1, 0.5) m, 4 m wide, on an 800 × 400 pane: 200 px/m, 2 m high, so it
// spans X2 in [−1, 3] and Y2 in [−0.5, 1.5].
TEST(PaneMapping, CentreAndWidthMapToThePane) {
  const kr::PaneMapping m({1.0, 0.5}, 4.0, {800, 400});
  EXPECT_EQ(m.px_per_m(), 200.0);
  EXPECT_EQ(m.height_m(), 2.0);
  expect_px(m.to_pixel({1.0, 0.5}), 400, 200);   // centre -> pane centre
  expect_px(m.to_pixel({-1.0, 1.5}), 0, 0);      // top-left corner of the window
  expect_px(m.to_pixel({3.0, 1.5}), 800, 0);     // top-right
  expect_px(m.to_pixel({3.0, -0.5}), 800, 400);  // bottom-right
  expect_px(m.to_pixel({-1.0, -0.5}), 0, 400);   // bottom-left
  const kr::Rect w = m.window_m();
  EXPECT_EQ(w.x_min, -1.0);
  EXPECT_EQ(w.x_max, 3.0);
  EXPECT_EQ(w.y_min, -0.5);
  EXPECT_EQ(w.y_max, 1.5);
  const kr::Rect p = m.pane_px();
  EXPECT_EQ(p.x_min, 0.0);
  EXPECT_EQ(p.y_min, 0.0);
  EXPECT_EQ(p.x_max, 800.0);
  EXPECT_EQ(p.y_max, 400.0);
}

TEST(PaneMapping, PixelsGrowRightAndDown) {
  const kr::PaneMapping m({0.0, 0.0}, 2.0, {100, 100});
  const Eigen::Vector2d centre = m.to_pixel({0.0, 0.0});
  EXPECT_GT(m.to_pixel({0.25, 0.0}).x(), centre.x());  // +X2 is right
  EXPECT_LT(m.to_pixel({0.0, 0.25}).y(), centre.y());  // +Y2 (up) is a smaller pixel row
  expect_px(m.to_pixel({0.0, 0.25}), 50, 37.5);
}

TEST(PaneMapping, KeepsTheAspectOfThePane) {
  // A tall pane: 3 m across 300 px, so 600 px show 6 m up and down.
  const kr::PaneMapping tall({0.0, 1.0}, 3.0, {300, 600});
  EXPECT_EQ(tall.height_m(), 6.0);
  EXPECT_EQ(tall.window_m().y_min, -2.0);
  EXPECT_EQ(tall.window_m().y_max, 4.0);
  // Square pixels: one metre is as many pixels across as up and down.
  const Eigen::Vector2d o = tall.to_pixel({0.0, 0.0});
  EXPECT_EQ(tall.to_pixel({1.0, 0.0}).x() - o.x(), o.y() - tall.to_pixel({0.0, 1.0}).y());
}

// to_screen inverts to_pixel. Both are one multiply-add each way: the round trip is within a
// few ulps of the larger of the point's and the centre's magnitude (<= 50 m): 1e-12 m.
TEST(PaneMapping, ToScreenInvertsToPixel) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int i = 0; i < 1000; ++i) {
    const kr::PaneMapping m({u(rng), u(rng)}, 0.5 + std::abs(u(rng)), {1 + i % 1280, 1 + (7 * i) % 720});
    const Eigen::Vector2d q(u(rng), u(rng));
    EXPECT_LE((m.to_screen(m.to_pixel(q)) - q).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(PaneMapping, RefusesBadWindowsAndPanes) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(kr::PaneMapping({0, 0}, 0.0, {10, 10}), std::invalid_argument);
  EXPECT_THROW(kr::PaneMapping({0, 0}, -1.0, {10, 10}), std::invalid_argument);
  EXPECT_THROW(kr::PaneMapping({0, 0}, nan, {10, 10}), std::invalid_argument);
  EXPECT_THROW(kr::PaneMapping({0, 0}, std::numeric_limits<double>::infinity(), {10, 10}), std::invalid_argument);
  EXPECT_THROW(kr::PaneMapping({nan, 0}, 1.0, {10, 10}), std::invalid_argument);
  EXPECT_THROW(kr::PaneMapping({0, 0}, 1.0, {0, 10}), std::invalid_argument);
  EXPECT_THROW(kr::PaneMapping({0, 0}, 1.0, {10, -1}), std::invalid_argument);
}

// Sagittal view (X2 = X, Y2 = Y), zoom on (10, 1, 5) m, 2 m wide, 200 × 100 px: 100 px/m.
TEST(Viewport, ZoomCentreIsThePaneCentre) {
  const kr::Viewport v(kr::plane_view(kr::Plane::sagittal), kr::Zoom{{10.0, 1.0, 5.0}, 2.0}, {200, 100});
  expect_px(v.to_pixel({10.0, 1.0, 5.0}), 100, 50);
  expect_px(v.to_pixel({10.0, 1.0, -7.0}), 100, 50);  // Z is the depth here: no effect
  expect_px(v.to_pixel({11.0, 1.5, 0.0}), 200, 0);    // 1 m forward, 0.5 m up: top-right corner
  expect_px(v.to_pixel({9.5, 0.75, 0.0}), 50, 75);
}

// Frontal view (X2 = −Z, Y2 = Y, seen from the front): the runner's right (+Z) is on the
// left half of the pane.
TEST(Viewport, FrontalViewPutsTheRunnersRightOnTheLeft) {
  const kr::Viewport v(kr::plane_view(kr::Plane::frontal), kr::Zoom{{12.0, 1.0, 0.0}, 2.0}, {200, 100});
  expect_px(v.to_pixel({12.0, 1.0, 0.0}), 100, 50, kPx);
  expect_px(v.to_pixel({3.0, 1.0, 0.5}), 50, 50, kPx);  // X is the depth: no effect
  expect_px(v.to_pixel({3.0, 1.25, -0.5}), 150, 25, kPx);
}

TEST(Viewport, LinesAreClippedToThePane) {
  // Window X2 in [−1, 1], Y2 in [−0.5, 0.5]; pane 200 × 100 px.
  const kr::Viewport v(kr::plane_view(kr::Plane::sagittal), kr::Zoom{{0.0, 0.0, 0.0}, 2.0}, {200, 100});
  // From the centre 3 m forward: leaves through the right edge at 200 px.
  auto s = v.line({0, 0, 0}, {3, 0, 0});
  ASSERT_TRUE(s);
  expect_px(s->a, 100, 50);
  expect_px(s->b, 200, 50);
  // Across the whole window diagonally, both ends outside: corner to corner of the pane
  // (Y2 up is y down: the end at +Y2 is the top row 0).
  s = v.line({-2, -1, 0}, {2, 1, 0});
  ASSERT_TRUE(s);
  expect_px(s->a, 0, 100);
  expect_px(s->b, 200, 0);
  // Above the window: nothing.
  EXPECT_FALSE(v.line({-0.5, 0.75, 0}, {0.5, 2.0, 0}));
  // A missing landmark (NaN): nothing.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(v.line({nan, nan, nan}, {0, 0, 0}));
  EXPECT_TRUE(std::isnan(v.to_pixel({nan, nan, nan}).x()));
}

// Whatever the view and zoom, a clipped line is inside the pane and on the unclipped
// projected line, and a line inside the window comes back as projected. "On the line":
// distance from it below 1e-9 of the pixel line's extent (rounding of the intersection,
// ~1e-13 relative, with room).
TEST(Viewport, NothingDrawsOutsideThePane) {
  std::mt19937_64 rng(1987);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  std::uniform_real_distribution<double> width(0.2, 4.0);
  int clipped = 0, kept = 0;
  for (int i = 0; i < 5000; ++i) {
    const kr::Viewport v(kr::View{angle(rng), 0.5 * angle(rng)}, kr::Zoom{{coord(rng), coord(rng), coord(rng)}, width(rng)},
                         {320 + i % 960, 240 + (3 * i) % 480});
    const Eigen::Vector3d a(coord(rng), coord(rng), coord(rng)), b(coord(rng), coord(rng), coord(rng));
    const auto s = v.line(a, b);
    const Eigen::Vector2d pa = v.to_pixel(a), pb = v.to_pixel(b);
    const kr::Rect pane = v.mapping.pane_px();
    const bool inside = kr::region_code(pa, pane) == kr::region::inside && kr::region_code(pb, pane) == kr::region::inside;
    if (!s) {
      ASSERT_FALSE(inside);
      continue;
    }
    ++clipped;
    ASSERT_EQ(kr::region_code(s->a, pane), kr::region::inside) << s->a.transpose();
    ASSERT_EQ(kr::region_code(s->b, pane), kr::region::inside) << s->b.transpose();
    const Eigen::Vector2d d = pb - pa;
    const double extent = d.norm();
    if (extent > 0) {
      const auto off_line = [&](const Eigen::Vector2d& p) { return std::abs(d.x() * (p.y() - pa.y()) - d.y() * (p.x() - pa.x())) / extent; };
      ASSERT_LE(off_line(s->a), 1e-9 * (1 + extent));
      ASSERT_LE(off_line(s->b), 1e-9 * (1 + extent));
    }
    if (inside) {
      ++kept;
      ASSERT_EQ(s->a, pa);
      ASSERT_EQ(s->b, pb);
    }
  }
  EXPECT_GT(clipped, 500);
  EXPECT_GT(kept, 50);
}

TEST(Viewport, RefusesAnInvalidViewOrZoom) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(kr::Viewport(kr::View{nan, 0}, kr::Zoom{{0, 0, 0}, 1.0}, {10, 10}), std::invalid_argument);
  EXPECT_THROW(kr::Viewport(kr::View{}, kr::Zoom{{0, 0, 0}, 0.0}, {10, 10}), std::invalid_argument);
  EXPECT_THROW(kr::Viewport(kr::View{}, kr::Zoom{{nan, 0, 0}, 1.0}, {10, 10}), std::invalid_argument);
}
