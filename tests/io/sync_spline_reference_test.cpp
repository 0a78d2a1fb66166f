// sync.spline against a reference written from its documented rules alone
// (plugins/sync/spline/rate_unification.hpp): per landmark, the runs of digitized frames are
// joined across gaps of at most max_gap frames (kinelab::math::valid_runs, bridge_gaps);
// each joined segment gets a natural spline per coordinate, evaluated point by point
// (NaturalCubicSpline::operator()); a sample whose source row lies within 1e-9 of a
// digitized frame takes that frame's value; samples outside every segment are missing.
// The plugin resamples blocks of landmarks with evaluate_sorted and copies on-frame samples,
// so this checks its bookkeeping (blocks of 4 landmarks and a partial block, gaps, isolated
// frames, half-missing points, one and three threads) bit for bit, not to a tolerance: both
// do the same arithmetic on each value.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include <kinelab/math/cubic_spline.hpp>

#include "io_fixture.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::Points2D;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Seven landmarks (a block of four and one of three) of smooth motion with gaps: short ones
/// (bridged by max_gap 5), a long one, an isolated digitized frame between long gaps, and
/// points with only u.
Points2D camera(const std::string& name, double fps, Eigen::Index frames, std::uint64_t seed) {
  Points2D p;
  p.camera = name;
  for (int l = 0; l < 7; ++l) p.landmarks.push_back("m" + std::to_string(l));
  p.fps = fps;
  p.resize_missing(frames);
  for (Eigen::Index f = 0; f < frames; ++f)
    for (Eigen::Index l = 0; l < 7; ++l) {
      const double t = static_cast<double>(f) / fps, w = 1.0 + 0.37 * static_cast<double>(l);
      p.uv_px(f, 2 * l) = 640.0 + 200.0 * std::sin(w * t) + 15.0 * std::sin(5.1 * w * t + 0.3);
      p.uv_px(f, 2 * l + 1) = 360.0 + 150.0 * std::cos(0.8 * w * t) + 9.0 * std::cos(4.3 * w * t);
    }
  std::uint64_t x = seed;
  auto next = [&](std::uint64_t n) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return static_cast<Eigen::Index>(x % n);
  };
  auto erase = [&](Eigen::Index l, Eigen::Index from, Eigen::Index count) {
    for (Eigen::Index f = std::max<Eigen::Index>(from, 0); f < std::min(frames, from + count); ++f)
      p.uv_px(f, 2 * l) = p.uv_px(f, 2 * l + 1) = kNaN;
  };
  for (Eigen::Index l = 0; l < 7; ++l) {
    for (int g = 0; g < 6; ++g) erase(l, next(static_cast<std::uint64_t>(frames)), 1 + next(5));
    erase(l, next(static_cast<std::uint64_t>(frames)), 30);
    p.uv_px(next(static_cast<std::uint64_t>(frames)), 2 * l + 1) = kNaN;  // only u: not digitized
  }
  erase(5, 100, 20);  // landmark 5: frame 120 alone between two long gaps
  erase(5, 121, 20);
  erase(6, 0, 12);    // landmark 6 starts late and ends early
  erase(6, frames - 9, 9);
  return p;
}

/// The documented resampling of `src` onto samples first_k .. first_k + samples - 1 at `rate`.
Points2D reference(const Points2D& src, double sync_frame, double rate, std::int64_t first_k, Eigen::Index samples,
                   Eigen::Index max_gap) {
  Points2D out;
  out.landmarks = src.landmarks;
  out.resize_missing(samples);
  const double rows_per_sample = src.fps / rate;
  const double offset_rows = sync_frame - static_cast<double>(src.first_frame);
  for (Eigen::Index l = 0; l < src.landmark_count(); ++l) {
    auto digitized = [&](Eigen::Index f) { return src.has(f, l); };
    const auto segments = kinelab::math::bridge_gaps(kinelab::math::valid_runs(src.frames(), digitized), max_gap);
    for (const auto& seg : segments) {
      std::vector<double> t, u, v;
      for (Eigen::Index f = seg.begin; f < seg.begin + seg.length; ++f)
        if (digitized(f)) {
          t.push_back(static_cast<double>(f));
          u.push_back(src.u(f, l));
          v.push_back(src.v(f, l));
        }
      kinelab::math::NaturalCubicSpline su, sv;
      if (t.size() >= 2) {
        su.fit(t, u);
        sv.fit(t, v);
      }
      for (Eigen::Index row = 0; row < samples; ++row) {
        double s = static_cast<double>(first_k + row) * rows_per_sample + offset_rows;
        if (s < t.front() - 1e-9 || s > t.back() + 1e-9) continue;
        const double nearest = std::round(s);
        const bool on_frame = std::fabs(s - nearest) <= 1e-9;
        if (on_frame) s = nearest;
        s = std::clamp(s, t.front(), t.back());
        if (on_frame && digitized(static_cast<Eigen::Index>(s))) {
          out.uv_px(row, 2 * l) = src.u(static_cast<Eigen::Index>(s), l);
          out.uv_px(row, 2 * l + 1) = src.v(static_cast<Eigen::Index>(s), l);
        } else if (t.size() >= 2) {
          out.uv_px(row, 2 * l) = su(s);
          out.uv_px(row, 2 * l + 1) = sv(s);
        }
      }
    }
  }
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SyncSpline, EqualsTheDocumentedRulesBitForBit) {
  // "a" runs at the base rate with a whole sync frame (most samples fall on its frames);
  // "b" at 40 fps with a fractional one (every sample is interpolated).
  const Points2D a = camera("a", 90.0, 600, 88172645463325252ull);
  const Points2D b = camera("b", 40.0, 270, 1234567891234567ull);
  const kinelab::Value::Map sync{{"a", kinelab::Value(7.0)}, {"b", kinelab::Value(3.37)}};
  for (unsigned threads : {1u, 3u}) {
    kinelab::test::TempDir dir;
    kinelab::testing::TestContext ctx(dir.path(), threads);
    const auto plugin = kinelab::test::stock_plugin("sync_spline");
    std::vector<std::pair<std::string, kinelab::Data>> inputs{
        {"points", kinelab::Data(std::make_shared<const Points2D>(a))},
        {"points", kinelab::Data(std::make_shared<const Points2D>(b))}};
    const auto out = plugin.run({{"sync_frames", sync}, {"rate", 90.0}, {"max_gap", 5}}, inputs, ctx).all<Points2D>("points");
    ASSERT_EQ(out.size(), 2u);
    std::int64_t values = 0;
    for (std::size_t c = 0; c < 2; ++c) {
      const Points2D& got = *out[c];
      const Points2D want = reference(c == 0 ? a : b, c == 0 ? 7.0 : 3.37, 90.0, got.first_frame, got.frames(), 5);
      ASSERT_EQ(got.uv_px.cols(), want.uv_px.cols());
      for (Eigen::Index r = 0; r < got.frames(); ++r)
        for (Eigen::Index col = 0; col < got.uv_px.cols(); ++col) {
          ASSERT_TRUE(same_bits(got.uv_px(r, col), want.uv_px(r, col)))
              << "camera " << c << " row " << r << " column " << col << ": " << got.uv_px(r, col) << " vs "
              << want.uv_px(r, col) << " (threads " << threads << ")";
          values += !std::isnan(got.uv_px(r, col));
        }
    }
    EXPECT_GT(values, 2 * 7 * 500);  // most samples have values; the test is not vacuous
  }
}

}  // namespace
