// fill.spline: which gaps are filled (<= max_gap), which stay missing (longer, leading,
// trailing), what filled samples carry, and the values against scipy's natural spline.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/csv_writer.hpp>

#include "io_fixture.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::Points3D;
using kinelab::testing::TestContext;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Landmark 0 on a straight line (a natural spline reproduces it exactly), landmark 1 smooth.
Eigen::Vector3d line_at(double f) { return {1.0 + 0.01 * f, 0.9 - 0.002 * f, -0.5 + 0.004 * f}; }
Eigen::Vector3d curve_at(double f) { return {std::sin(0.05 * f), std::cos(0.03 * f), 0.1 * std::sin(0.11 * f)}; }

Points3D trajectory(Eigen::Index frames) {
  Points3D p;
  p.landmarks = {"line", "curve"};
  p.fps = 100.0;
  p.first_frame = 7;
  p.t0_s = 0.07;
  p.resize_missing(frames);
  for (Eigen::Index f = 0; f < frames; ++f) {
    p.at(f, 0) = line_at(static_cast<double>(f));
    p.at(f, 1) = curve_at(static_cast<double>(f));
    p.residual_px(f, 0) = p.residual_px(f, 1) = 0.5;
    p.cameras_used(f, 0) = p.cameras_used(f, 1) = 2;
  }
  return p;
}

void erase(Points3D& p, Eigen::Index l, Eigen::Index first, Eigen::Index count) {
  for (Eigen::Index f = first; f < first + count; ++f) {
    p.at(f, l) = Eigen::Vector3d::Constant(kNaN);
    p.residual_px(f, l) = kNaN;
    p.cameras_used(f, l) = 0;
  }
}

std::shared_ptr<const Points3D> fill(const std::shared_ptr<const Points3D>& in, std::int64_t max_gap, TestContext& ctx) {
  const auto plugin = kinelab::test::stock_plugin("fill_spline");
  const auto out = plugin.run({{"max_gap", kinelab::Value(max_gap)}},
                                             {{"points", kinelab::Data(in)}}, ctx);
  return out.all<Points3D>("points").at(0);
}

TEST(FillSpline, FillsGapsUpToMaxGapOnly) {
  Points3D p = trajectory(100);
  erase(p, 0, 0, 4);    // leading: never filled (nothing before it)
  erase(p, 0, 20, 3);   // 3 <= 10: filled
  erase(p, 0, 40, 10);  // 10 <= 10: filled (the limit is inclusive)
  erase(p, 0, 60, 11);  // 11 > 10: stays missing
  erase(p, 0, 95, 5);   // trailing: never filled
  const auto in = std::make_shared<const Points3D>(p);
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto out = fill(in, 10, ctx);
  for (Eigen::Index f = 0; f < 100; ++f) {
    const bool measured = in->has(f, 0);
    const bool should_fill = (f >= 20 && f < 23) || (f >= 40 && f < 50);
    if (measured) {
      EXPECT_EQ(out->at(f, 0), in->at(f, 0)) << f;  // measured samples untouched
      EXPECT_EQ(out->residual_px(f, 0), 0.5);
      EXPECT_EQ(out->cameras_used(f, 0), 2);
    } else if (should_fill) {
      ASSERT_TRUE(out->has(f, 0)) << f;
      // On the line to 1e-13 m (values ~1 m; rounding only).
      EXPECT_LT((out->at(f, 0) - line_at(static_cast<double>(f))).cwiseAbs().maxCoeff(), 1e-13) << f;
      EXPECT_TRUE(std::isnan(out->residual_px(f, 0))) << f;  // marks the sample as interpolated
      EXPECT_EQ(out->cameras_used(f, 0), 0) << f;
    } else {
      EXPECT_FALSE(out->has(f, 0)) << f;
    }
  }
  EXPECT_FALSE(in->has(21, 0));  // the input object is not modified
  for (Eigen::Index f = 0; f < 100; ++f) EXPECT_EQ(out->at(f, 1), in->at(f, 1));  // no gaps: unchanged
  bool logged = false;
  for (const auto& line : kinelab::test::log_text(ctx))
    logged = logged || line == "info: filled 13 samples in 2 gaps of at most 10 frames; 1 longer gaps left missing";
  EXPECT_TRUE(logged);
}

TEST(FillSpline, FilledValuesEqualScipyNaturalSpline) {
  // One spline through every valid frame of the joined run: frames 0..29 with gaps 8..10
  // and 17..18 (both <= 5), the run ending at a long gap 30..39 that splits the signal.
  Points3D p = trajectory(60);
  erase(p, 1, 8, 3);
  erase(p, 1, 17, 2);
  erase(p, 1, 30, 10);
  const auto in = std::make_shared<const Points3D>(p);
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto out = fill(in, 5, ctx);
  std::string knots = "t,y\n", query = "x\n";
  for (Eigen::Index f = 0; f < 30; ++f) {
    if (!in->has(f, 1)) {
      kinelab::io::append_number(query, static_cast<double>(f));
      query += "\n";
      continue;
    }
    kinelab::io::append_number(knots, static_cast<double>(f));
    knots += ",";
    kinelab::io::append_number(knots, in->at(f, 1).x());
    knots += "\n";
  }
  kinelab::test::write_file(dir / "knots.csv", knots);
  kinelab::test::write_file(dir / "query.csv", query);
  const auto script = kinelab::test::source_dir() / "tests/io/scripts/natural_spline_reference.py";
  const auto r = kinelab::test::run({kinelab::test::python(), script.string(), (dir / "knots.csv").string(),
                                     (dir / "query.csv").string(), (dir / "ref.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ref = kinelab::io::read_csv(dir / "ref.csv");
  ASSERT_EQ(ref.rows, 5u);
  for (std::size_t i = 0; i < ref.rows; ++i) {
    const auto f = static_cast<Eigen::Index>(ref.at(i, 0));
    // 1e-14 m on values <= 1 m: same knots, same system, rounding only (see cubic_spline_test).
    EXPECT_NEAR(out->at(f, 1).x(), ref.at(i, 1), 1e-14) << f;
    // And close to the true curve (spline error for this smooth signal is ~1e-5 m).
    EXPECT_NEAR(out->at(f, 1).x(), curve_at(static_cast<double>(f)).x(), 1e-4) << f;
  }
  for (Eigen::Index f = 30; f < 40; ++f) EXPECT_FALSE(out->has(f, 1)) << f;
}

TEST(FillSpline, PartlyMissingPointIsMissingAndSingleSamplesAreKept) {
  Points3D p = trajectory(10);
  p.xyz_m(3, 3 * 0 + 1) = kNaN;  // Y only: the point counts as missing and is filled whole
  erase(p, 1, 0, 10);
  p.at(5, 1) = Eigen::Vector3d(1, 2, 3);  // a lone sample between two long gaps
  const auto in = std::make_shared<const Points3D>(p);
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto out = fill(in, 3, ctx);
  EXPECT_LT((out->at(3, 0) - line_at(3.0)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_EQ(out->at(5, 1), Eigen::Vector3d(1, 2, 3));
  for (Eigen::Index f : {0, 4, 6, 9}) EXPECT_FALSE(out->has(f, 1)) << f;
}

}  // namespace
