// Randomised property test of clip_segment against an independent brute-force reference:
// sample the segment densely, keep the samples inside the closed rectangle, and compare
// the first and last of them with the clipped end points.
//
// Tolerance from the sampling step. With samples at t = k/N, the part inside is one
// interval [t0, t1] (the rectangle is convex); the first inside sample lies less than one
// step after t0, the last less than one step before t1. So each clipped end point must be
// within one step length h = |b − a|/N of the reference's, plus rounding (a sample within
// an ulp of an edge may be judged either way: 1e-9 of the box's size covers it with room).
// When no sample is inside, the inside part (if any) lies between two samples: the clipped
// segment may exist but must be shorter than h. When clip_segment returns nothing, no sample
// may lie inside the rectangle shrunk by that rounding margin.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "kinelab/render/clipping.hpp"

namespace kr = kinelab::render;

namespace {

constexpr int kSamples = 20000;  // N: the step is 1/20000 of the segment

struct Reference {
  std::optional<Eigen::Vector2d> first;  ///< first sample inside
  Eigen::Vector2d last;                  ///< last sample inside
  bool deep = false;                     ///< a sample inside the rectangle shrunk by `margin`
};

bool inside(const Eigen::Vector2d& p, const kr::Rect& r, double margin) {
  return p.x() >= r.x_min + margin && p.x() <= r.x_max - margin && p.y() >= r.y_min + margin &&
         p.y() <= r.y_max - margin;
}

Reference brute_force(const kr::Segment2& s, const kr::Rect& r, double margin) {
  Reference ref;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = static_cast<double>(k) / kSamples;
    const Eigen::Vector2d p = s.a + t * (s.b - s.a);
    if (inside(p, r, 0.0)) {
      if (!ref.first) ref.first = p;
      ref.last = p;
    }
    if (inside(p, r, margin)) ref.deep = true;
  }
  return ref;
}

// Parameter of the point of the segment's line nearest p, and p's distance from the line.
std::pair<double, double> on_line(const kr::Segment2& s, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return {0.0, (p - s.a).norm()};
  const double t = (p - s.a).dot(d) / len2;
  return {t, (s.a + t * d - p).norm()};
}

// A coordinate uniform in [lo, hi], snapped to a multiple of `grid` 30% of the time so that
// ends on edges, segments along edges and lines through corners come up often.
double coordinate(std::mt19937_64& rng, double lo, double hi, double grid) {
  const double v = std::uniform_real_distribution<double>(lo, hi)(rng);
  return std::bernoulli_distribution(0.3)(rng) ? std::round(v / grid) * grid : v;
}

void check_random_segments(const kr::Rect& r, std::uint64_t seed, int count) {
  const double size = std::max(r.x_max - r.x_min, r.y_max - r.y_min);
  const double margin = 1e-9 * size;
  const double grid = size / 8.0;
  std::mt19937_64 rng(seed);
  int accepted = 0, rejected = 0, slivers = 0;
  for (int i = 0; i < count; ++i) {
    const double w = r.x_max - r.x_min, h = r.y_max - r.y_min;
    const kr::Segment2 s{{coordinate(rng, r.x_min - w, r.x_max + w, grid), coordinate(rng, r.y_min - h, r.y_max + h, grid)},
                         {coordinate(rng, r.x_min - w, r.x_max + w, grid), coordinate(rng, r.y_min - h, r.y_max + h, grid)}};
    const double step = (s.b - s.a).norm() / kSamples;
    const double tol = step + margin;
    const Reference ref = brute_force(s, r, margin);
    const std::optional<kr::Segment2> got = kr::clip_segment(s, r);
    SCOPED_TRACE(testing::Message() << "segment (" << s.a.transpose() << ") -> (" << s.b.transpose() << ")");
    if (!got) {
      ++rejected;
      ASSERT_FALSE(ref.deep) << "nothing returned, but a sample lies inside";
      continue;
    }
    ++accepted;
    // Whatever comes back is inside the closed rectangle, on the segment, in its direction.
    ASSERT_EQ(kr::region_code(got->a, r), kr::region::inside) << got->a.transpose();
    ASSERT_EQ(kr::region_code(got->b, r), kr::region::inside) << got->b.transpose();
    const auto [ta, da] = on_line(s, got->a);
    const auto [tb, db] = on_line(s, got->b);
    ASSERT_LE(da, margin);
    ASSERT_LE(db, margin);
    ASSERT_GE(ta, -1e-12);
    ASSERT_LE(tb, 1.0 + 1e-12);
    ASSERT_LE(ta, tb + 1e-12);
    if (!ref.first) {
      ++slivers;
      ASSERT_LE((got->b - got->a).norm(), tol) << "a clipped part longer than a sampling step between samples";
      continue;
    }
    ASSERT_LE((got->a - *ref.first).norm(), tol) << "start " << got->a.transpose() << " vs " << ref.first->transpose();
    ASSERT_LE((got->b - ref.last).norm(), tol) << "end " << got->b.transpose() << " vs " << ref.last.transpose();
  }
  // The generator exercises both outcomes (the test would say little otherwise).
  EXPECT_GT(accepted, count / 5);
  EXPECT_GT(rejected, count / 5);
  testing::Test::RecordProperty("accepted", accepted);
  testing::Test::RecordProperty("rejected", rejected);
  testing::Test::RecordProperty("slivers", slivers);
}

}  // namespace

TEST(ClipSegmentProperty, MatchesDenseSamplingOnAUnitSizedBox) {
  check_random_segments(kr::Rect{0.0, 0.0, 4.0, 2.0}, 1987, 3000);
}

TEST(ClipSegmentProperty, MatchesDenseSamplingOnAPixelPane) {
  check_random_segments(kr::Rect{0.0, 0.0, 1280.0, 720.0}, 12, 3000);
}

TEST(ClipSegmentProperty, MatchesDenseSamplingOffTheOrigin) {
  check_random_segments(kr::Rect{-3.25, 10.5, -1.0, 11.0}, 45, 3000);
}
