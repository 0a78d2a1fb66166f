// Zoom following a landmark with a fixed width (follow.hpp), gaps included.
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "kinelab/data/points3d.hpp"
#include "kinelab/render/follow.hpp"

namespace kr = kinelab::render;

namespace {

// head, hip over 7 frames; the hip is missing in frames 0, 1 (before it is first seen),
// 4 and 5 (a gap), present in 2, 3 and 6.
kinelab::Points3D hurdler() {
  kinelab::Points3D p;
  p.landmarks = {"head", "hip"};
  p.fps = 100.0;
  p.resize_missing(7);
  for (Eigen::Index f = 0; f < 7; ++f) p.at(f, 0) = Eigen::Vector3d(0.08 * f, 1.75, 0.0);
  p.at(2, 1) = Eigen::Vector3d(0.16, 1.0, 0.05);
  p.at(3, 1) = Eigen::Vector3d(0.24, 1.02, 0.04);
  p.at(6, 1) = Eigen::Vector3d(0.48, 1.1, 0.01);
  return p;
}

}  // namespace

TEST(LandmarkFollow, CentresFollowTheLandmarkAndHoldThroughGaps) {
  const kinelab::Points3D p = hurdler();
  const kr::LandmarkFollow follow(p, "hip", 1.5);
  ASSERT_EQ(follow.frames(), 7);
  ASSERT_EQ(follow.held.size(), 7u);
  // Before the first sighting: the first known position (frame 2).
  EXPECT_EQ(follow.centres_m[0], p.at(2, 1));
  EXPECT_EQ(follow.centres_m[1], p.at(2, 1));
  EXPECT_TRUE(follow.held[0]);
  EXPECT_TRUE(follow.held[1]);
  // Present: the landmark itself.
  EXPECT_EQ(follow.centres_m[2], p.at(2, 1));
  EXPECT_EQ(follow.centres_m[3], p.at(3, 1));
  EXPECT_FALSE(follow.held[2]);
  EXPECT_FALSE(follow.held[3]);
  // The gap reuses the last known centre (frame 3), not the next one.
  EXPECT_EQ(follow.centres_m[4], p.at(3, 1));
  EXPECT_EQ(follow.centres_m[5], p.at(3, 1));
  EXPECT_TRUE(follow.held[4]);
  EXPECT_TRUE(follow.held[5]);
  EXPECT_EQ(follow.centres_m[6], p.at(6, 1));
  EXPECT_FALSE(follow.held[6]);
  // The width is fixed.
  for (Eigen::Index f = 0; f < 7; ++f) {
    EXPECT_EQ(follow.zoom(f).width_m, 1.5);
    EXPECT_EQ(follow.zoom(f).centre_m, follow.centres_m[static_cast<std::size_t>(f)]);
  }
}

// Drawn through a viewport, the followed landmark sits at the pane's centre in every frame
// it is present, whatever the view (rounding of eq. 3 and the mapping: 1e-12 px).
TEST(LandmarkFollow, TheLandmarkStaysAtThePaneCentre) {
  const kinelab::Points3D p = hurdler();
  const kr::LandmarkFollow follow(p, "hip", 1.5);
  for (const kr::View view : {kr::View::from_degrees(45.0, -45.0), kr::View::from_degrees(0.0, -90.0),
                              kr::plane_view(kr::Plane::frontal)}) {
    for (Eigen::Index f = 0; f < follow.frames(); ++f) {
      const kr::Viewport v(view, follow.zoom(f), {640, 480});
      if (follow.held[static_cast<std::size_t>(f)]) continue;
      const Eigen::Vector2d px = v.to_pixel(p.at(f, 1));
      EXPECT_NEAR(px.x(), 320.0, 1e-12) << "frame " << f;
      EXPECT_NEAR(px.y(), 240.0, 1e-12) << "frame " << f;
    }
  }
}

TEST(LandmarkFollow, RefusesAnUnknownLandmarkWithASuggestion) {
  const kinelab::Points3D p = hurdler();
  try {
    kr::LandmarkFollow(p, "hpi", 1.0);
    ADD_FAILURE() << "nothing thrown";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'hpi'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'hip'"), std::string::npos) << e.what();
  }
}

TEST(LandmarkFollow, RefusesALandmarkNeverSeenAndBadWidths) {
  kinelab::Points3D p = hurdler();
  p.landmarks.push_back("toe");  // a third landmark, missing everywhere
  p.xyz_m.conservativeResize(Eigen::NoChange, 9);
  p.xyz_m.rightCols(3).setConstant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(kr::LandmarkFollow(p, "toe", 1.0), std::invalid_argument);
  EXPECT_THROW(kr::LandmarkFollow(p, "hip", 0.0), std::invalid_argument);
  EXPECT_THROW(kr::LandmarkFollow(p, "hip", std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  kinelab::Points3D empty;
  empty.landmarks = {"hip"};
  empty.resize_missing(0);
  EXPECT_THROW(kr::LandmarkFollow(empty, "hip", 1.0), std::invalid_argument);
}

TEST(LandmarkFollow, FrameOutOfRangeIsRefused) {
  const kr::LandmarkFollow follow(hurdler(), "hip", 1.0);
  EXPECT_THROW((void)follow.zoom(7), std::out_of_range);
  EXPECT_THROW((void)follow.zoom(-1), std::out_of_range);
  EXPECT_EQ(follow.held.size(), 7u);
}
