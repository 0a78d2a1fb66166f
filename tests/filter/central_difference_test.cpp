// Finite-difference derivatives: exact on quadratics (first) and cubics (second), gaps,
// and the documented truncation bounds on a sinusoid.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/math/central_difference.hpp>

namespace {

using kinelab::math::central_difference;
using kinelab::math::central_second_difference;

TEST(FilterCentralDifference, FirstDerivativeIsExactOnQuadratics) {
  const double h = 0.01;
  Eigen::VectorXd x(25);
  for (Eigen::Index i = 0; i < 25; ++i) {
    const double t = 0.37 + h * static_cast<double>(i);
    x[i] = 3.0 + 2.0 * t - 4.5 * t * t;
  }
  const Eigen::VectorXd d = central_difference(x, h);
  for (Eigen::Index i = 0; i < 25; ++i) {
    const double t = 0.37 + h * static_cast<double>(i);
    // Exact formula; only rounding of x (~4e-16) amplified by 1/h: 1e-11 is ample.
    EXPECT_NEAR(d[i], 2.0 - 9.0 * t, 1e-11) << "sample " << i;  // includes both one-sided ends
  }
}

TEST(FilterCentralDifference, SecondDerivativeIsExactOnCubics) {
  const double h = 0.01;
  Eigen::VectorXd x(25);
  for (Eigen::Index i = 0; i < 25; ++i) {
    const double t = -0.2 + h * static_cast<double>(i);
    x[i] = 1.0 - t + 2.0 * t * t + 7.0 * t * t * t;
  }
  const Eigen::VectorXd d = central_second_difference(x, h);
  for (Eigen::Index i = 0; i < 25; ++i) {
    const double t = -0.2 + h * static_cast<double>(i);
    // Rounding (~2e-16 · |x| ≈ 3e-16) amplified by ~12/h²: 1e-10 bounds it.
    EXPECT_NEAR(d[i], 4.0 + 42.0 * t, 1e-10) << "sample " << i;
  }
}

TEST(FilterCentralDifference, GapsSplitTheSignalAndShortRunsAreDocumented) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Runs: [0] single, [2, 4) two samples, [5, 8) three, [9, 14) five of t² (h = 0.5).
  Eigen::VectorXd x(14);
  x << 1.0, nan, 2.0, 3.0, nan, 0.0, 1.0, 4.0, nan, 0.0, 0.25, 1.0, 2.25, 4.0;
  const Eigen::VectorXd d = central_difference(x, 0.5);
  EXPECT_TRUE(std::isnan(d[0]));  // no derivative from one sample
  EXPECT_TRUE(std::isnan(d[1]));
  EXPECT_DOUBLE_EQ(d[2], 2.0);    // two samples: (3 - 2) / 0.5 at both
  EXPECT_DOUBLE_EQ(d[3], 2.0);
  EXPECT_TRUE(std::isnan(d[4]));
  // 0, 1, 4 at t = 0, 0.5, 1 s are 4t²: three samples, exact, derivative 8t = 0, 4, 8.
  EXPECT_DOUBLE_EQ(d[5], 0.0);
  EXPECT_DOUBLE_EQ(d[6], 4.0);
  EXPECT_DOUBLE_EQ(d[7], 8.0);
  // The five samples are t² for t = 0, 0.5, ... 2: derivative 2t, exact.
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(d[9 + k], 2.0 * 0.5 * k, 1e-14);
  // Changing another run does not change this one.
  Eigen::VectorXd y = x;
  y[7] = 100.0;
  const Eigen::VectorXd e = central_difference(y, 0.5);
  for (int k = 9; k < 14; ++k) EXPECT_EQ(e[k], d[k]);
  const Eigen::VectorXd s = central_second_difference(x, 0.5);
  EXPECT_TRUE(std::isnan(s[2]) && std::isnan(s[3]));  // fewer than 3 samples
  for (int k = 5; k < 8; ++k) EXPECT_DOUBLE_EQ(s[k], (4.0 - 2.0 + 0.0) / 0.25);  // 3 samples: central value
  for (int k = 9; k < 14; ++k) EXPECT_NEAR(s[k], 2.0, 1e-13);
}

TEST(FilterCentralDifference, TruncationErrorStaysWithinTheDocumentedBounds) {
  // x = sin(w t): |x'''| <= w³, |x''''| <= w⁴. The Peano kernels of all four formulas keep
  // one sign, so the leading error terms are strict bounds: first derivative interior
  // h²/6 · w³, ends h²/3 · w³; second derivative interior h²/12 · w⁴, ends 11h²/12 · w⁴.
  // Margins: 1e-4 relative and the rounding (~4 eps / h, ~16 eps / h²).
  const double w = 2.0 * 3.141592653589793 * 2.0, h = 0.005;
  const Eigen::Index n = 300;
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = std::sin(w * h * static_cast<double>(i));
  const Eigen::VectorXd d = central_difference(x, h);
  const Eigen::VectorXd s = central_second_difference(x, h);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = h * static_cast<double>(i);
    const bool end = i == 0 || i == n - 1;
    const double bound1 = (end ? 1.0 / 3.0 : 1.0 / 6.0) * h * h * w * w * w * 1.0001 + 1e-12;
    const double bound2 = (end ? 11.0 / 12.0 : 1.0 / 12.0) * h * h * w * w * w * w * 1.0001 + 1e-7;
    EXPECT_LE(std::abs(d[i] - w * std::cos(w * t)), bound1) << i;
    EXPECT_LE(std::abs(s[i] + w * w * std::sin(w * t)), bound2) << i;
  }
}

TEST(FilterCentralDifference, RejectsABadStep) {
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(central_difference(x, 0.0), kinelab::Error);
  EXPECT_THROW(central_second_difference(x, -1.0), kinelab::Error);
  EXPECT_THROW(central_difference(x, std::nan("")), kinelab::Error);
}

}  // namespace
