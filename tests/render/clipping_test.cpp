// Cohen–Sutherland clipping by 4-bit region codes (the paper's ref. 15) on cases worked by
// hand, against the rectangle [0, 4] × [0, 2]. The cases are chosen so every intersection is
// a short exact binary fraction: results are compared exactly unless a tolerance is given.
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

#include <gtest/gtest.h>

#include "kinelab/render/clipping.hpp"

namespace kr = kinelab::render;
namespace region = kinelab::render::region;

namespace {

const kr::Rect box{0.0, 0.0, 4.0, 2.0};

std::optional<kr::Segment2> clip(double ax, double ay, double bx, double by) {
  return kr::clip_segment(kr::Segment2{{ax, ay}, {bx, by}}, box);
}

void expect_segment(const std::optional<kr::Segment2>& got, double ax, double ay, double bx, double by) {
  ASSERT_TRUE(got.has_value()) << "nothing returned, expected (" << ax << ", " << ay << ")-(" << bx << ", " << by << ")";
  EXPECT_EQ(got->a, Eigen::Vector2d(ax, ay)) << got->a.transpose();
  EXPECT_EQ(got->b, Eigen::Vector2d(bx, by)) << got->b.transpose();
}

}  // namespace

// The nine regions around the rectangle, the edges and the corners.
TEST(RegionCode, EveryRegion) {
  const struct {
    double x, y;
    std::uint8_t code;
  } cases[] = {
      {2, 1, region::inside},
      {-1, 1, region::left},
      {5, 1, region::right},
      {2, -1, region::below},
      {2, 3, region::above},
      {-1, -1, region::left | region::below},
      {-1, 3, region::left | region::above},
      {5, -1, region::right | region::below},
      {5, 3, region::right | region::above},
  };
  for (const auto& c : cases)
    EXPECT_EQ(kr::region_code({c.x, c.y}, box), c.code) << "(" << c.x << ", " << c.y << ")";
  // The bits are the four distinct powers of two of the method.
  EXPECT_EQ(region::left | region::right | region::below | region::above, 15);
  EXPECT_EQ(region::left & region::right, 0);
}

TEST(RegionCode, EdgesAndCornersAreInside) {
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0, 1), Eigen::Vector2d(4, 1), Eigen::Vector2d(2, 0),
                                  Eigen::Vector2d(2, 2), Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 2),
                                  Eigen::Vector2d(0, 2), Eigen::Vector2d(4, 0)})
    EXPECT_EQ(kr::region_code(p, box), region::inside) << p.transpose();
  // Just beyond an edge is outside.
  EXPECT_EQ(kr::region_code({std::nextafter(0.0, -1.0), 1.0}, box), region::left);
  EXPECT_EQ(kr::region_code({2.0, std::nextafter(2.0, 3.0)}, box), region::above);
}

TEST(RegionCode, InfinitySetsBitsNanSetsNone) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(kr::region_code({-inf, inf}, box), region::left | region::above);
  EXPECT_EQ(kr::region_code({nan, 1.0}, box), region::inside);  // documented: NaN sets no bit
  EXPECT_EQ(kr::region_code({nan, 5.0}, box), region::above);
}

TEST(ClipSegment, FullyInsideIsUnchanged) {
  expect_segment(clip(0.5, 0.5, 3.5, 1.5), 0.5, 0.5, 3.5, 1.5);
  expect_segment(clip(0, 0, 4, 2), 0, 0, 4, 2);  // corner to corner: the diagonal
}

TEST(ClipSegment, FullyOutsideTriviallyRejected) {
  // Both ends share a bit.
  EXPECT_FALSE(clip(-3, 1, -1, 1.5));   // left, left
  EXPECT_FALSE(clip(5, -1, 9, 1));      // right|below, right
  EXPECT_FALSE(clip(-1, 3, 5, 2.5));    // left|above, right|above
  EXPECT_FALSE(clip(1, -0.5, 3, -2));   // below, below
}

TEST(ClipSegment, FullyOutsideNotTriviallyRejected) {
  // left (1) and above (8) share no bit, but the line y = x + 2.5 passes above the corner
  // (0, 2): the first move lands on x = 0 at y = 2.5, still above, sharing the bit with b.
  EXPECT_FALSE(clip(-1, 1.5, 0.5, 3));
  // below (4) and right (2), past the bottom-right corner: y = x − 4.5 meets y = 0 at
  // x = 4.5, which is right, as b is.
  EXPECT_FALSE(clip(3.5, -1, 6.5, 2));
}

TEST(ClipSegment, CrossingOneEdge) {
  expect_segment(clip(2, 1, 6, 1), 2, 1, 4, 1);        // out through the right edge
  expect_segment(clip(1, 3, 1, 0.5), 1, 2, 1, 0.5);    // in through the top edge
  expect_segment(clip(-2, 0, 2, 1), 0, 0.5, 2, 1);     // in through the left edge: y = x/4 + 1/2
  expect_segment(clip(3, 1, 3, -7), 3, 1, 3, 0);       // out through the bottom edge
}

TEST(ClipSegment, CrossingTwoEdges) {
  expect_segment(clip(-2, 1, 6, 1), 0, 1, 4, 1);            // left and right, horizontal
  expect_segment(clip(2.5, -1, 2.5, 3), 2.5, 0, 2.5, 2);    // bottom and top, vertical
  expect_segment(clip(-1, 0.5, 5, 2), 0, 0.75, 4, 1.75);  // y = x/4 + 3/4, through left and right
  expect_segment(clip(-1, 0, 2, 3), 0, 1, 1, 2);            // left then top: y = x + 1
  // From one corner region to the opposite: left|below to right|above, y = x/2 + 1/2,
  // entering through the left edge at (0, 1/2) and leaving through the top at (3, 2).
  expect_segment(clip(-2, -0.5, 6, 3.5), 0, 0.5, 3, 2);
}

TEST(ClipSegment, KeepsTheDirection) {
  expect_segment(clip(6, 1, 2, 1), 4, 1, 2, 1);
  expect_segment(clip(6, 1, -2, 1), 4, 1, 0, 1);
}

TEST(ClipSegment, TouchingACornerGivesThePoint) {
  // y = x + 2 passes through the corner (0, 2) only, from left to above.
  expect_segment(clip(-1, 1, 1, 3), 0, 2, 0, 2);
  // y = x − 4 passes through the bottom-right corner (4, 0) only, from below to right.
  expect_segment(clip(3, -1, 5, 1), 4, 0, 4, 0);
  // Ending exactly on a corner from outside.
  expect_segment(clip(6, 4, 4, 2), 4, 2, 4, 2);
}

TEST(ClipSegment, TouchingAnEdge) {
  expect_segment(clip(1, 2, 3, 2), 1, 2, 3, 2);      // along the top edge: inside (closed)
  expect_segment(clip(-1, 2, 5, 2), 0, 2, 4, 2);     // along the top edge line, beyond both ends
  expect_segment(clip(2, 5, 2, 2), 2, 2, 2, 2);      // ending on the edge from outside
  EXPECT_FALSE(clip(-1, std::nextafter(2.0, 3.0), 5, std::nextafter(2.0, 3.0)));  // an ulp above
}

TEST(ClipSegment, DegeneratePoint) {
  expect_segment(clip(1, 1, 1, 1), 1, 1, 1, 1);  // inside
  expect_segment(clip(4, 0, 4, 0), 4, 0, 4, 0);  // on a corner
  EXPECT_FALSE(clip(5, 1, 5, 1));                // outside
  EXPECT_FALSE(clip(-1, -1, -1, -1));            // outside, in a corner region
}

TEST(ClipSegment, MissingEndPointGivesNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(clip(nan, 1, 2, 1));  // a NaN would code as inside: refused first
  EXPECT_FALSE(clip(1, 1, 2, nan));
  EXPECT_FALSE(clip(-std::numeric_limits<double>::infinity(), 1, 2, 1));
}

TEST(ClipSegment, RefusesAnInvalidRectangle) {
  const kr::Segment2 s{{0, 0}, {1, 1}};
  EXPECT_THROW(kr::clip_segment(s, kr::Rect{1, 0, 0, 1}), std::invalid_argument);  // x_min > x_max
  EXPECT_THROW(kr::clip_segment(s, kr::Rect{0, 1, 1, 0}), std::invalid_argument);  // y_min > y_max
  EXPECT_THROW(kr::clip_segment(s, kr::Rect{0, 0, std::numeric_limits<double>::quiet_NaN(), 1}),
               std::invalid_argument);
  // A rectangle of zero width is a segment: allowed.
  expect_segment(kr::clip_segment(kr::Segment2{{-1, 0.5}, {1, 0.5}}, kr::Rect{0, 0, 0, 1}), 0, 0.5, 0, 0.5);
}
