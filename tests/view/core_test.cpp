// The viewer's logic without a window: the playback clock, the free view's φ/θ from a drag,
// picking the link under the mouse, the rubber band's zoom, the angle of two links, the zoom
// that fits a trial. References are closed forms worked out in the comments.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "link_angle.hpp"
#include "orbit.hpp"
#include "pane_content.hpp"
#include "picking.hpp"
#include "playback_clock.hpp"
#include "scene.hpp"

namespace {

using kinelab_view::Link;
using kinelab_view::Orbit;
using kinelab_view::PlaybackClock;
using kinelab_view::Scene;
namespace render = kinelab::render;

constexpr double kDeg = 180.0 / std::numbers::pi;

// A leg of three landmarks in the sagittal (XY) plane, one frame: hip (0, 1, 0), knee
// (0.1, 0.5, 0), ankle (0, 0, 0); links hip-knee (0) and knee-ankle (1), and a missing
// fourth landmark `toe` in a link of its own (2).
Scene leg() {
  Scene s;
  s.points.landmarks = {"hip", "knee", "ankle", "toe"};
  s.points.fps = 100;
  s.points.resize_missing(1);
  s.points.at(0, 0) = Eigen::Vector3d(0, 1, 0);
  s.points.at(0, 1) = Eigen::Vector3d(0.1, 0.5, 0);
  s.points.at(0, 2) = Eigen::Vector3d(0, 0, 0);
  s.model = kinelab::BodyModel{};
  s.model->landmarks = s.points.landmarks;
  s.model->links = {{"hip", "knee", ""}, {"knee", "ankle", ""}, {"ankle", "toe", ""}};
  s.resolve_links();
  return s;
}

// The sagittal view (screen right = +X, up = +Y), centred on (0, 0.5, 0), 2 m across a
// 200 x 200 pane: 100 px per metre, lab (x, y, 0) at pixel (100 + 100 x, 100 - 100 (y - 0.5)).
render::Viewport sagittal_pane() {
  return render::Viewport(render::plane_view(render::Plane::sagittal), {Eigen::Vector3d(0, 0.5, 0), 2.0}, {200, 200});
}

TEST(ViewPlaybackClock, AdvancesByElapsedTimeKeepingFractionsOfAFrame) {
  PlaybackClock clock(100, 100.0);
  EXPECT_FALSE(clock.advance(1.0)) << "paused: no frame change";
  clock.play();
  // 0.25 s at 100 Hz is exactly 25 frames (binary fractions: no rounding).
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(clock.advance(0.25));
  EXPECT_EQ(clock.frame(), 75);
  // 0.0078125 s = 0.78125 frame: no change, but the fraction is kept; four of them make 3.125.
  EXPECT_FALSE(clock.advance(0.0078125));
  for (int i = 0; i < 3; ++i) clock.advance(0.0078125);
  EXPECT_EQ(clock.frame(), 78);
  clock.set_speed(2.0);
  clock.advance(0.125);  // 25 frames at double speed, plus the 0.125 kept: 78 + 25 = 103 -> wraps to 3
  EXPECT_EQ(clock.frame(), 3);
}

TEST(ViewPlaybackClock, StopsAtTheEndWithoutLoopStepsAndSeeksClamped) {
  PlaybackClock clock(10, 50.0);
  clock.set_loop(false);
  clock.play();
  clock.advance(1.0);  // 50 frames asked, 10 there
  EXPECT_EQ(clock.frame(), 9);
  EXPECT_FALSE(clock.playing());
  clock.play();
  clock.step(-3);
  EXPECT_EQ(clock.frame(), 6);
  EXPECT_FALSE(clock.playing()) << "a step pauses";
  clock.step(100);
  EXPECT_EQ(clock.frame(), 9);
  clock.seek(-5);
  EXPECT_EQ(clock.frame(), 0);
  EXPECT_THROW(PlaybackClock(0, 50.0), std::invalid_argument);
  EXPECT_THROW(PlaybackClock(5, 0.0), std::invalid_argument);
}

TEST(ViewOrbit, DragTurnsPhiAcrossAndThetaUpAtHalfADegreePerPixel) {
  Orbit o;
  o.drag(20, 0);
  EXPECT_DOUBLE_EQ(o.phi_deg, 10.0);
  EXPECT_DOUBLE_EQ(o.theta_deg, 0.0);
  o.drag(0, -40);  // up the screen: the viewpoint rises
  EXPECT_DOUBLE_EQ(o.theta_deg, 20.0);
  o.drag(0, -1000);
  EXPECT_DOUBLE_EQ(o.theta_deg, 90.0) << "held at the top";
  o.phi_deg = 170;
  o.drag(40, 0);
  EXPECT_DOUBLE_EQ(o.phi_deg, -170.0) << "wrapped into (-180, 180]";
  // The view is the render library's, in radians.
  EXPECT_NEAR(o.view().phi_rad, -170.0 / kDeg, 1e-15);
  EXPECT_NEAR(o.view().theta_rad, 90.0 / kDeg, 1e-15);
}

TEST(ViewPicking, PicksTheLinkUnderTheMouseAndNothingFarAway) {
  const Scene s = leg();
  const auto vp = sagittal_pane();
  // The thigh's midpoint (0.05, 0.75, 0) is at pixel (105, 75), the shank's (0.05, 0.25, 0) at (105, 125).
  EXPECT_EQ(kinelab_view::pick_link(s, 0, vp, {105, 75}), std::optional<std::size_t>(0));
  EXPECT_EQ(kinelab_view::pick_link(s, 0, vp, {108, 126}), std::optional<std::size_t>(1));
  EXPECT_EQ(kinelab_view::pick_link(s, 0, vp, {20, 20}), std::nullopt);
  EXPECT_EQ(kinelab_view::pick_link(s, 5, vp, {105, 75}), std::nullopt) << "no such frame";
  // Within 8 px: 7 px right of the knee's pixel (110, 100) is nearer the shank or thigh ends.
  EXPECT_TRUE(kinelab_view::pick_link(s, 0, vp, {117, 100}).has_value());
  EXPECT_FALSE(kinelab_view::pick_link(s, 0, vp, {120, 100}).has_value());
  EXPECT_DOUBLE_EQ(kinelab_view::distance_to_segment_px({3, 4}, {0, 0}, {0, 0}), 5.0);
  EXPECT_DOUBLE_EQ(kinelab_view::distance_to_segment_px({5, 3}, {0, 0}, {10, 0}), 3.0);
}

TEST(ViewZoomRect, TheRectangleFillsThePaneAfterTheZoom) {
  const auto vp = sagittal_pane();
  const render::Zoom current{Eigen::Vector3d(0, 0.5, 0), 2.0};
  // Pixels (50, 50)-(150, 100): 100 x 50 px, centre (100, 75) = lab (0, 0.75); in a square
  // pane the width that keeps it all is 100 px = 1 m.
  const auto z = kinelab_view::zoom_to_rect(vp, current, {150, 100}, {50, 50});
  ASSERT_TRUE(z);
  EXPECT_NEAR(z->centre_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(z->centre_m.y(), 0.75, 1e-12);
  EXPECT_NEAR(z->centre_m.z(), 0.0, 1e-12);
  EXPECT_NEAR(z->width_m, 1.0, 1e-12);
  // The rectangle's left edge (lab x = -0.5) is then the pane's left edge.
  const render::Viewport zoomed(vp.projection.view, *z, {200, 200});
  const Eigen::Vector2d left = zoomed.to_pixel(Eigen::Vector3d(-0.5, 1.0, 0));
  EXPECT_NEAR(left.x(), 0.0, 1e-9);
  EXPECT_NEAR(left.y(), 50.0, 1e-9);
  EXPECT_FALSE(kinelab_view::zoom_to_rect(vp, current, {10, 10}, {12, 60})) << "3 px across: a click";
}

TEST(ViewZoomRect, InATurnedViewTheRectanglesCentreComesToThePanesCentre) {
  const render::View view = render::View::from_degrees(30, 20);
  const render::Zoom current{Eigen::Vector3d(0.2, 0.9, -0.3), 3.0};
  const render::Viewport vp(view, current, {300, 200});
  const auto z = kinelab_view::zoom_to_rect(vp, current, {40, 30}, {100, 90});
  ASSERT_TRUE(z);
  const render::Viewport zoomed(view, *z, {300, 200});
  // The lab point under the rectangle's centre (70, 60) before is at the pane's centre after.
  const Eigen::Vector2d s = vp.mapping.to_screen({70, 60});
  const Eigen::Vector3d lab = vp.projection.matrix.transpose() * Eigen::Vector3d(s.x(), s.y(), 0.0);
  const Eigen::Vector2d after = zoomed.to_pixel(lab);
  EXPECT_NEAR(after.x(), 150.0, 1e-9);
  EXPECT_NEAR(after.y(), 100.0, 1e-9);
  // 60 x 60 px in a 3:2 pane: the height rules, 60 px · 1.5 = 90 px of the old 100 px/m.
  EXPECT_NEAR(z->width_m, 90.0 / 100.0, 1e-12);
}

TEST(ViewLinkAngle, SharedLandmarkGivesTheJointAngle) {
  const Scene s = leg();
  // Thigh and shank meet at the knee; each is 0.1 m off the vertical over 0.5 m, so the knee
  // angle is 180° − 2·atan(0.1/0.5) = 157.38°.
  const auto a = kinelab_view::link_angle_deg(s.points, 0, s.links[0], s.links[1]);
  ASSERT_TRUE(a);
  EXPECT_NEAR(*a, 180.0 - 2.0 * std::atan2(0.1, 0.5) * kDeg, 1e-10);
  // Order does not matter.
  EXPECT_NEAR(*kinelab_view::link_angle_deg(s.points, 0, s.links[1], s.links[0]), *a, 1e-10);
  EXPECT_FALSE(kinelab_view::link_angle_deg(s.points, 0, s.links[0], s.links[2])) << "the toe is missing";
}

TEST(ViewLinkAngle, LinksWithoutACommonLandmarkUseTheirOwnDirections) {
  Scene s = leg();
  s.points.at(0, 3) = Eigen::Vector3d(0.3, 0, 0);
  // hip->knee (0.1, -0.5, 0) against ankle->toe (0.3, 0, 0): acos(0.1 / |(0.1, -0.5)|) = 78.69°.
  const auto a = kinelab_view::link_angle_deg(s.points, 0, s.links[0], s.links[2]);
  ASSERT_TRUE(a);
  EXPECT_NEAR(*a, std::acos(0.1 / std::hypot(0.1, 0.5)) * kDeg, 1e-9);
}

TEST(ViewFitZoom, EveryLandmarkOfEveryFrameIsInThePane) {
  Scene s = leg();
  s.points.resize_missing(3);
  for (int f = 0; f < 3; ++f) {
    s.points.at(f, 0) = Eigen::Vector3d(f * 1.5, 1, 0.2);
    s.points.at(f, 1) = Eigen::Vector3d(f * 1.5 + 0.1, 0.5, -0.1);
    s.points.at(f, 2) = Eigen::Vector3d(f * 1.5, 0, 0);
  }
  for (const auto& view : {render::View::from_degrees(0, 0), render::View::from_degrees(40, -30),
                           render::plane_view(render::Plane::transverse)}) {
    const auto zoom = kinelab_view::fit_zoom(s.points, view, {320, 180});
    const render::Viewport vp(view, zoom, {320, 180});
    for (int f = 0; f < 3; ++f)
      for (int l = 0; l < 3; ++l) {
        const Eigen::Vector2d px = vp.to_pixel(s.points.at(f, l));
        EXPECT_GT(px.x(), 0);
        EXPECT_LT(px.x(), 320);
        EXPECT_GT(px.y(), 0);
        EXPECT_LT(px.y(), 180);
      }
  }
  Scene empty;
  empty.points.landmarks = {"a"};
  empty.points.fps = 10;
  empty.points.resize_missing(2);
  EXPECT_THROW(kinelab_view::fit_zoom(empty.points, {}, {10, 10}), std::invalid_argument);
}

// The pane's picture for the leg in the sagittal pane: by the closed form above the hip is at
// pixel (100, 50), the knee (110, 100), the ankle (100, 150). Link 2 (ankle-toe) has no toe:
// not drawn. The picked link 1 is highlighted; the legs' names are neither left_ nor right_:
// the centre side. Off: no paths; on: one path per landmark (empty with one frame).
TEST(ViewPaneContent, LinksAndLandmarksWhereTheViewportPutsThemPickedOnesHighlighted) {
  const Scene s = leg();
  kinelab_view::PaneContent c;
  kinelab_view::fill_pane_content(s, sagittal_pane(), 0, false, {1}, c);
  ASSERT_EQ(c.picture.links.size(), 2u);
  EXPECT_EQ(c.picture.pane.width_px, 200);
  const auto near = [](const Eigen::Vector2d& p, double x, double y) { return (p - Eigen::Vector2d(x, y)).norm() < 1e-9; };
  EXPECT_TRUE(near(c.picture.links[0].px.a, 100, 50) && near(c.picture.links[0].px.b, 110, 100));
  EXPECT_TRUE(near(c.picture.links[1].px.a, 110, 100) && near(c.picture.links[1].px.b, 100, 150));
  EXPECT_FALSE(c.picture.links[0].highlighted);
  EXPECT_TRUE(c.picture.links[1].highlighted);
  EXPECT_EQ(c.picture.links[0].side, kinelab_draw::Side::centre);
  ASSERT_EQ(c.landmarks.size(), 3u);
  EXPECT_TRUE(near(c.landmarks[2], 100, 150));
  EXPECT_TRUE(c.picture.trajectories.empty());
  kinelab_view::fill_pane_content(s, sagittal_pane(), 0, true, {}, c);
  EXPECT_EQ(c.picture.trajectories.size(), 4u);
  EXPECT_FALSE(c.picture.links[1].highlighted) << "the vectors are reused, the flags set again";
  kinelab_view::fill_pane_content(s, sagittal_pane(), 5, false, {}, c);
  EXPECT_TRUE(c.picture.links.empty() && c.landmarks.empty()) << "a frame outside the points";
}

}  // namespace
