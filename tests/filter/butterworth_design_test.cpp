// The zero-lag Butterworth design: −3 dB at the cutoff, the Butterworth magnitude law, and
// the coefficients against scipy.signal.butter.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/math/butterworth.hpp>

#include "filter_test_data.hpp"

namespace {

using kinelab::math::ButterworthDesign;
using kinelab::math::design_zero_lag_butterworth;
using kinelab_filter_test::exact;
using kinelab_filter_test::numbers_of;
using kinelab_filter_test::run_scipy_batch;

struct Case {
  int order;
  double cutoff_hz;
  double fs_hz;
};
const Case kCases[] = {{2, 6.0, 70.0},    {4, 6.0, 69.953364423717531}, {4, 10.0, 100.0}, {4, 45.0, 100.0},
                       {4, 49.9, 100.0},  {6, 6.0, 100.0},              {8, 12.0, 200.0}, {10, 2.0, 100.0},
                       {4, 1.0, 200.0},   {10, 0.5, 1000.0},            {4, 0.05, 250.0}};

// Rounding bound of a design's response. A section's denominator at DC, 1 + a1 + a2 = 4K²/a0
// with K = tan(π f_p / fs), is a difference of O(1) numbers, so a response loses about
// eps / K² to cancellation (measured: at most 0.5 eps/K² at DC, 0.1 eps/K² at f_c); 1e-12
// covers the rest (tan near π/2 for cutoffs close to Nyquist).
double rounding_bound(const ButterworthDesign& d) {
  const double k = std::tan(std::numbers::pi * d.pass_cutoff_hz / d.sample_rate_hz);
  return 1e-12 + 2.0 * std::numeric_limits<double>::epsilon() / (k * k);
}

// |H_zl|² from the transfer function b, a (a second evaluation path besides the sections).
double zero_lag_power_from_tf(const ButterworthDesign& d, double f_hz) {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * std::numbers::pi * f_hz / d.sample_rate_hz);
  std::complex<double> num = 0.0, den = 0.0, zk = 1.0;
  for (std::size_t k = 0; k < d.b.size(); ++k, zk *= z1) {
    num += d.b[k] * zk;
    den += d.a[k] * zk;
  }
  return std::pow(std::norm(num / den), 2.0);
}

TEST(FilterButterworthDesign, ZeroLagFilterIsMinus3dBAtTheCutoff) {
  for (const Case& c : kCases) {
    const ButterworthDesign d = design_zero_lag_butterworth(c.order, c.cutoff_hz, c.fs_hz);
    SCOPED_TRACE("order " + std::to_string(c.order) + ", " + exact(c.cutoff_hz) + " Hz at " + exact(c.fs_hz) + " Hz");
    // The zero-lag amplitude is |H_pass|²; its power |H_zl|² must be 1/2 (−3.0103 dB).
    const double amplitude = d.zero_lag_gain(c.cutoff_hz);
    const double power = amplitude * amplitude;
    const double tol = rounding_bound(d);
    EXPECT_NEAR(power, 0.5, tol);
    EXPECT_NEAR(10.0 * std::log10(power), -3.0102999566398120, 10.0 * tol);  // 10/ln10 · tol/0.5 < 10 tol
    // The same from the single transfer function b, a. That form is ill-conditioned at
    // high order and low cutoff (why filtering uses the sections): checked for m <= 4 with
    // 1000× the section bound.
    if (d.pass_order <= 4) {
      EXPECT_NEAR(zero_lag_power_from_tf(d, c.cutoff_hz), 0.5, 1000.0 * tol);
    }
    // Unity gain at DC, a zero at the Nyquist frequency.
    EXPECT_NEAR(d.zero_lag_gain(0.0), 1.0, tol);
    EXPECT_LT(d.zero_lag_gain(c.fs_hz / 2.0), 1e-12);
    // One pass alone is −3 dB (|H_pass|² = 1/2) at the corrected pass cutoff, above f_c.
    EXPECT_NEAR(std::norm(d.pass_response(d.pass_cutoff_hz)), 0.5, tol);
    EXPECT_GT(d.pass_cutoff_hz, c.cutoff_hz);
    EXPECT_EQ(d.pass_order, c.order / 2);
    EXPECT_EQ(d.pad_samples(), 3 * (c.order / 2 + 1));
  }
}

TEST(FilterButterworthDesign, WinterCorrectionForTwoPassesOfSecondOrder) {
  const ButterworthDesign d = design_zero_lag_butterworth(4, 6.0, 70.0);
  // Winter (2009) quotes C = 0.802 for a second-order filter run twice.
  EXPECT_NEAR(d.correction, std::pow(std::sqrt(2.0) - 1.0, 0.25), 1e-15);
  EXPECT_NEAR(d.correction, 0.802, 5e-4);
  EXPECT_NEAR(std::tan(std::numbers::pi * d.pass_cutoff_hz / 70.0), std::tan(std::numbers::pi * 6.0 / 70.0) / d.correction,
              1e-14);
}

TEST(FilterButterworthDesign, FollowsTheButterworthMagnitudeLaw) {
  // |H_pass(f)|² = 1 / (1 + (tan(π f/fs) / tan(π f_p/fs))^(2m)) at every frequency: the
  // bilinear transform with pre-warping of the analog prototype.
  for (const Case& c : kCases) {
    const ButterworthDesign d = design_zero_lag_butterworth(c.order, c.cutoff_hz, c.fs_hz);
    const double kp = std::tan(std::numbers::pi * d.pass_cutoff_hz / c.fs_hz);
    double previous = 2.0;
    for (int i = 0; i <= 200; ++i) {
      const double f = c.fs_hz / 2.0 * i / 200.0 * 0.999;
      const double r = std::tan(std::numbers::pi * f / c.fs_hz) / kp;
      const double expected = 1.0 / (1.0 + std::pow(r, 2.0 * d.pass_order));
      const double got = std::norm(d.pass_response(f));
      EXPECT_NEAR(got, expected, rounding_bound(d)) << "f " << f;
      EXPECT_LE(got, previous + 1e-15) << "not monotone at " << f;  // maximally flat, no ripple
      previous = got;
    }
  }
}

TEST(FilterButterworthDesign, CoefficientsMatchScipyButter) {
  std::vector<std::vector<std::string>> commands;
  for (const Case& c : kCases) commands.push_back({"butter", std::to_string(c.order), exact(c.cutoff_hz), exact(c.fs_hz)});
  const auto outputs = run_scipy_batch(commands);
  for (std::size_t i = 0; i < std::size(kCases); ++i) {
    const Case& c = kCases[i];
    const ButterworthDesign d = design_zero_lag_butterworth(c.order, c.cutoff_hz, c.fs_hz);
    const auto& lines = outputs[i];
    ASSERT_EQ(lines.size(), 2u);
    const std::vector<double> b = numbers_of(lines[0], 1), a = numbers_of(lines[1], 1);
    ASSERT_EQ(b.size(), d.b.size());
    ASSERT_EQ(a.size(), d.a.size());
    // Both are products of the same analytic factors; differences are rounding (coefficients
    // are at most ~C(m, m/2) in size): 1e-12 relative to the largest.
    const double scale_b = *std::max_element(b.begin(), b.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
    for (std::size_t k = 0; k < b.size(); ++k) EXPECT_NEAR(d.b[k], b[k], 1e-12 * std::abs(scale_b)) << "b" << k;
    double scale_a = 0.0;
    for (double v : a) scale_a = std::max(scale_a, std::abs(v));
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(d.a[k], a[k], 1e-12 * scale_a) << "a" << k;
  }
}

TEST(FilterButterworthDesign, RejectsOrdersAndCutoffsItCannotDesign) {
  EXPECT_THROW(design_zero_lag_butterworth(3, 6.0, 100.0), kinelab::Error);
  EXPECT_THROW(design_zero_lag_butterworth(0, 6.0, 100.0), kinelab::Error);
  EXPECT_THROW(design_zero_lag_butterworth(4, 50.0, 100.0), kinelab::Error);
  EXPECT_THROW(design_zero_lag_butterworth(4, 0.0, 100.0), kinelab::Error);
  EXPECT_THROW(design_zero_lag_butterworth(4, 6.0, 0.0), kinelab::Error);
  EXPECT_NO_THROW(design_zero_lag_butterworth(4, 49.9, 100.0));
}

}  // namespace
