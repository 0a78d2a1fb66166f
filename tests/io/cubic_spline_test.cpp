// Natural cubic spline: closed forms, scipy's CubicSpline(bc_type='natural') as an
// independent reference, and the run/gap helpers.
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/csv_writer.hpp>
#include <kinelab/math/cubic_spline.hpp>

#include "support/test_support.hpp"

namespace {

using kinelab::math::NaturalCubicSpline;

TEST(NaturalCubicSpline, ThreeKnotClosedForm) {
  // Knots (0,0), (1,1), (2,0): 4 M1 = 6(-1 - 1) gives M1 = -3, so on [0, 1]
  // S(x) = x - (x^3 - x)/2 = 1.5 x - 0.5 x^3, and by symmetry S(2 - x) = S(x).
  const std::vector<double> t{0, 1, 2}, y{0, 1, 0};
  const NaturalCubicSpline s(t, y);
  EXPECT_EQ(s.second_derivatives()[0], 0.0);
  EXPECT_DOUBLE_EQ(s.second_derivatives()[1], -3.0);
  EXPECT_EQ(s.second_derivatives()[2], 0.0);
  for (double x : {0.0, 0.1, 0.25, 0.5, 0.9, 1.0}) {
    const double expected = 1.5 * x - 0.5 * x * x * x;
    // A few ulps: the closed form and the spline round differently.
    EXPECT_NEAR(s(x), expected, 4e-16) << x;
    EXPECT_NEAR(s(2.0 - x), expected, 4e-16) << x;
    EXPECT_NEAR(s.derivative(x), 1.5 - 1.5 * x * x, 4e-16) << x;
  }
}

TEST(NaturalCubicSpline, TwoKnotsIsTheLine) {
  const std::vector<double> t{1.0, 3.0}, y{2.0, 6.0};
  const NaturalCubicSpline s(t, y);
  EXPECT_EQ(s(1.0), 2.0);
  EXPECT_EQ(s(2.0), 4.0);
  EXPECT_EQ(s(3.0), 6.0);
  EXPECT_EQ(s.derivative(2.5), 2.0);
}

TEST(NaturalCubicSpline, ReproducesStraightLinesAndPassesThroughKnots) {
  // A line has M = 0, which solves the system exactly: the spline is the line (to rounding).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(0.1, 2.0), value(-5.0, 5.0);
  std::vector<double> t{0.0}, line{3.0}, wiggly{value(rng)};
  for (int i = 1; i < 40; ++i) {
    t.push_back(t.back() + step(rng));
    line.push_back(3.0 - 0.75 * t.back());
    wiggly.push_back(value(rng));
  }
  const NaturalCubicSpline s(t, line);
  for (double x = t.front(); x <= t.back(); x += 0.37) EXPECT_NEAR(s(x), 3.0 - 0.75 * x, 1e-13) << x;
  const NaturalCubicSpline w(t, wiggly);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(w(t[i]), wiggly[i]) << "knot " << i;  // exactly
}

TEST(NaturalCubicSpline, CubicIsNotReproducedByNaturalEnds) {
  // x^3 has S'' = 6x != 0 at the ends, so the natural spline must differ from it (a check
  // that the end conditions really are the natural ones, not not-a-knot or clamped).
  std::vector<double> t, y;
  for (int i = 0; i <= 10; ++i) {
    t.push_back(i);
    y.push_back(static_cast<double>(i * i * i));
  }
  const NaturalCubicSpline s(t, y);
  EXPECT_EQ(s.second_derivatives().back(), 0.0);
  EXPECT_GT(std::fabs(s(9.5) - 9.5 * 9.5 * 9.5), 0.1);
}

TEST(NaturalCubicSpline, EvaluateSortedMatchesPointwise) {
  const std::vector<double> t{0, 0.5, 2, 2.1, 4}, y{1, -1, 3, 2.5, 0};
  const NaturalCubicSpline s(t, y);
  std::vector<double> x, out(200);
  for (int i = 0; i < 200; ++i) x.push_back(4.0 * i / 199.0);
  s.evaluate_sorted(x, out);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(out[i], s(x[i])) << x[i];
}

// The fit leaves out work that cannot change a bit (a factorisation row whose inputs repeat
// the previous row's is copied, a multiplication by a knot spacing of 1 is skipped, the
// power form of an interval is formed only when it is evaluated). Reference: the same
// Thomas algorithm and power form written out plainly, every operation done every time;
// the two must agree exactly on frame-like knots (runs of spacing 1 broken by gaps and by
// irregular spacing), so the comparison is bit for bit.
TEST(NaturalCubicSpline, ShortcutsDoNotChangeABit) {
  std::vector<double> t, y;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-0.5, 0.5);
  for (int f = 0; f < 3000; ++f) {
    if ((f % 397 > 390) || (f > 1200 && f < 1210 && f % 3 != 0)) continue;  // gaps of 1..6 frames
    const double knot = f < 2500 ? f : 2500 + (f - 2500) * 1.37 + 0.01 * (f % 5);  // then irregular
    t.push_back(knot);
    y.push_back(500.0 + 120.0 * std::sin(0.013 * f) + noise(rng));
  }
  const std::size_t n = t.size();
  // Plain Thomas algorithm, as documented in cubic_spline.hpp.
  std::vector<double> sup(n, 0.0), inv_den(n, 0.0), m(n, 0.0), inv_h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) inv_h[i] = 1.0 / (t[i + 1] - t[i]);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h_prev = t[i] - t[i - 1], h = t[i + 1] - t[i], sub = i == 1 ? 0.0 : h_prev;
    inv_den[i] = 1.0 / (2.0 * (h_prev + h) - sub * sup[i - 1]);
    sup[i] = i + 2 == n ? 0.0 : h * inv_den[i];
  }
  double slope_prev = (y[1] - y[0]) * inv_h[0];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double slope = (y[i + 1] - y[i]) * inv_h[i], sub = i == 1 ? 0.0 : t[i] - t[i - 1];
    m[i] = (6.0 * (slope - slope_prev) - sub * m[i - 1]) * inv_den[i];
    slope_prev = slope;
  }
  for (std::size_t i = n - 2; i >= 1; --i) m[i] -= sup[i] * m[i + 1];
  NaturalCubicSpline s(t, y), v;
  v.fit_on_knots_of(s, y);
  ASSERT_EQ(s.second_derivatives().size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(s.second_derivatives()[i], m[i]) << i;
    ASSERT_EQ(v.second_derivatives()[i], m[i]) << i;
  }
  // Values at points inside every interval, sorted and one by one, against the power form.
  std::vector<double> x, out(2 * (n - 1));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    x.push_back(t[i] + 0.3 * (t[i + 1] - t[i]));
    x.push_back(t[i] + 0.8 * (t[i + 1] - t[i]));
  }
  s.evaluate_sorted(x, out);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::size_t i = k / 2;
    const double h = t[i + 1] - t[i], d = x[k] - t[i];
    const double b = (y[i + 1] - y[i]) * inv_h[i] - h * (2.0 * m[i] + m[i + 1]) / 6.0, c = 0.5 * m[i],
                 e = (m[i + 1] - m[i]) * inv_h[i] / 6.0;
    const double want = y[i] + d * (b + d * (c + d * e));
    ASSERT_EQ(out[k], want) << x[k];
    ASSERT_EQ(s(x[k]), want) << x[k];
  }
}

// The state is behind a pimpl: a copy is independent of the original, a moved-from spline
// can be assigned again.
TEST(NaturalCubicSpline, CopiesAreIndependentAndMovedFromSplinesCanBeReassigned) {
  const std::vector<double> t{0, 1, 2, 3}, y{0, 1, 0, 1}, other{5, 4, 6, 5};
  NaturalCubicSpline a(t, y);
  NaturalCubicSpline copy = a;
  a.fit(t, other);
  EXPECT_EQ(copy(1.5), NaturalCubicSpline(t, y)(1.5));
  EXPECT_EQ(a(1.5), NaturalCubicSpline(t, other)(1.5));
  NaturalCubicSpline moved = std::move(a);
  EXPECT_EQ(moved(2.0), 6.0);
  a = copy;  // NOLINT(bugprone-use-after-move): assigning a moved-from spline is allowed
  EXPECT_EQ(a.knots(), 4u);
  EXPECT_EQ(a(1.5), copy(1.5));
}

TEST(NaturalCubicSpline, RefusesBadKnots) {
  const std::vector<double> one{1.0}, t{0, 1, 1}, y{0, 1, 2}, y2{0, 1};
  EXPECT_THROW(NaturalCubicSpline(one, one), kinelab::Error);
  EXPECT_THROW(NaturalCubicSpline(t, y), kinelab::Error);
  EXPECT_THROW(NaturalCubicSpline(y, y2), kinelab::Error);
  NaturalCubicSpline unfitted;
  EXPECT_THROW(unfitted(0.5), kinelab::Error);
}

TEST(NaturalCubicSpline, AgreesWithScipy) {
  // 60 non-uniform knots with random values, 500 query points (knots included).
  kinelab::test::TempDir dir;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> step(0.05, 1.5), value(-100.0, 100.0);
  std::vector<double> t{-3.0}, y{value(rng)};
  for (int i = 1; i < 60; ++i) {
    t.push_back(t.back() + step(rng));
    y.push_back(value(rng));
  }
  std::string knots = "t,y\n", query = "x\n";
  for (std::size_t i = 0; i < t.size(); ++i) {
    kinelab::io::append_number(knots, t[i]);
    knots += ",";
    kinelab::io::append_number(knots, y[i]);
    knots += "\n";
  }
  std::vector<double> x;
  for (int i = 0; i < 500; ++i) x.push_back(t.front() + (t.back() - t.front()) * i / 499.0);
  x.insert(x.end(), t.begin(), t.end());
  for (double xi : x) {
    kinelab::io::append_number(query, xi);
    query += "\n";
  }
  kinelab::test::write_file(dir / "knots.csv", knots);
  kinelab::test::write_file(dir / "query.csv", query);
  const auto script = kinelab::test::source_dir() / "tests/io/scripts/natural_spline_reference.py";
  const auto r = kinelab::test::run({kinelab::test::python(), script.string(), (dir / "knots.csv").string(),
                                     (dir / "query.csv").string(), (dir / "ref.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ref = kinelab::io::read_csv(dir / "ref.csv");
  ASSERT_EQ(ref.rows, x.size());
  const NaturalCubicSpline s(t, y);
  // Tolerance 1e-12 relative to max|y| = 100: both solve the same strictly diagonally
  // dominant tridiagonal system in double precision (scipy through LAPACK's banded solver,
  // we by the Thomas algorithm); its condition number is below 3, so the two solutions
  // differ by a few hundred ulps of the values at most (~1e-14 relative).
  double worst = 0.0, worst_slope = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(ref.at(i, 0), x[i]);
    worst = std::max(worst, std::fabs(s(x[i]) - ref.at(i, 1)));
    worst_slope = std::max(worst_slope, std::fabs(s.derivative(x[i]) - ref.at(i, 2)));
  }
  EXPECT_LT(worst, 1e-12 * 100.0);
  // Slopes are differences of values over steps >= 0.05: up to 1/0.05 = 20x larger error.
  EXPECT_LT(worst_slope, 20 * 1e-12 * 100.0);
  std::cout << "max |kinelab - scipy| value " << worst << ", slope " << worst_slope << "\n";
}

TEST(SampleRuns, ValidRunsAndBridgedGaps) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> v{1, 1, nan, 1, nan, nan, nan, 1, 1, nan};
  const auto runs =
      kinelab::math::valid_runs(static_cast<Eigen::Index>(v.size()), [&](Eigen::Index i) { return !std::isnan(v[i]); });
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].begin, 0);
  EXPECT_EQ(runs[0].length, 2);
  EXPECT_EQ(runs[1].begin, 3);
  EXPECT_EQ(runs[1].length, 1);
  EXPECT_EQ(runs[2].begin, 7);
  EXPECT_EQ(runs[2].length, 2);

  const auto gap1 = kinelab::math::bridge_gaps(runs, 1);  // joins the 1-sample gap, not the 3-sample one
  ASSERT_EQ(gap1.size(), 2u);
  EXPECT_EQ(gap1[0].begin, 0);
  EXPECT_EQ(gap1[0].length, 4);
  EXPECT_EQ(gap1[1].begin, 7);
  EXPECT_EQ(gap1[1].length, 2);
  EXPECT_EQ(kinelab::math::bridge_gaps(runs, 2).size(), 2u);  // 3 > 2: still two
  const auto gap3 = kinelab::math::bridge_gaps(runs, 3);       // 3 <= 3: one segment
  ASSERT_EQ(gap3.size(), 1u);
  EXPECT_EQ(gap3[0].length, 9);  // never extends over the trailing missing sample
  EXPECT_EQ(kinelab::math::bridge_gaps(runs, 0).size(), 3u);
}

}  // namespace
