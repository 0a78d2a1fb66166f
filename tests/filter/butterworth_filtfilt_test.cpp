// Zero-lag filtering: a sinusoid at the cutoff, scipy.signal.filtfilt on Winter's walking
// data, and gaps that split the signal.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <kinelab/math/butterworth.hpp>

#include "filter_test_data.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::math::ButterworthDesign;
using kinelab::math::design_zero_lag_butterworth;
using kinelab::math::filtfilt;
using kinelab::math::FiltfiltStats;
using namespace kinelab_filter_test;

// Least-squares amplitude and phase of a sinusoid of frequency f in y[begin, end).
void fit_sinusoid(const Eigen::VectorXd& y, double f_hz, double fs_hz, Eigen::Index begin, Eigen::Index end,
                  double& amplitude, double& phase_rad) {
  Eigen::MatrixXd basis(end - begin, 2);
  for (Eigen::Index i = begin; i < end; ++i) {
    const double w = 2.0 * std::numbers::pi * f_hz * static_cast<double>(i) / fs_hz;
    basis(i - begin, 0) = std::sin(w);
    basis(i - begin, 1) = std::cos(w);
  }
  const Eigen::Vector2d c = basis.colPivHouseholderQr().solve(y.segment(begin, end - begin));
  amplitude = c.norm();
  phase_rad = std::atan2(c[1], c[0]);
}

TEST(FilterButterworthFiltfilt, SinusoidAtTheCutoffLosesHalfItsPowerWithoutLag) {
  for (int order : {2, 4, 8}) {
    const double fs = 70.0, fc = 6.0;
    const ButterworthDesign d = design_zero_lag_butterworth(order, fc, fs);
    const Eigen::Index n = 20000;
    for (double f : {fc, 2.0 * fc, 0.5 * fc}) {
      Eigen::VectorXd x(n);
      for (Eigen::Index i = 0; i < n; ++i) x[i] = std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) / fs + 0.3);
      const Eigen::VectorXd y = filtfilt(d, x);
      double amplitude = 0.0, phase = 0.0;
      // The middle half: the start-up transients (pole radius < 0.9) have decayed by 1e-200.
      fit_sinusoid(y, f, fs, n / 4, 3 * n / 4, amplitude, phase);
      SCOPED_TRACE("order " + std::to_string(order) + ", f " + exact(f));
      // Least squares over 10000 samples recovers amplitude and phase to ~1e-13; 1e-9 leaves margin.
      EXPECT_NEAR(amplitude, d.zero_lag_gain(f), 1e-9);
      if (f == fc) {
        EXPECT_NEAR(amplitude * amplitude, 0.5, 1e-9);
      }
      EXPECT_NEAR(phase, 0.3, 1e-9);  // zero lag
    }
  }
}

TEST(FilterButterworthFiltfilt, ConstantSignalPassesUnchanged) {
  const ButterworthDesign d = design_zero_lag_butterworth(6, 5.0, 100.0);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(50, 1.234);
  const Eigen::VectorXd y = filtfilt(d, x);
  EXPECT_LT((y.array() - 1.234).abs().maxCoeff(), 1e-13);  // steady-state initial conditions
}

TEST(FilterButterworthFiltfilt, MatchesScipyFiltfiltOnWinterWalkingData) {
  KINELAB_REQUIRE_SHARED_DATA(file, "kinematics/WinterTableA1.txt");
  const WinterTable t = read_winter_table(file);
  ASSERT_EQ(t.xy_cm.rows(), 106);
  ASSERT_EQ(t.xy_cm.cols(), 16);
  // Total orders 2, 4 (one biquad), 6 (biquad + first-order section), 8 (two biquads: the
  // cascade against scipy's single transfer function).
  const std::vector<std::pair<int, double>> cases{{4, 6.0}, {2, 3.0}, {6, 6.0}, {8, 8.0}, {4, 20.0}};
  std::vector<std::vector<std::string>> commands;
  for (const auto& [order, cutoff] : cases) commands.push_back({"winter", std::to_string(order), exact(cutoff)});
  const auto outputs = run_scipy_batch(commands);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto [order, cutoff] = cases[i];
    SCOPED_TRACE("order " + std::to_string(order) + ", cutoff " + exact(cutoff) + " Hz");
    const auto& lines = outputs[i];
    ASSERT_EQ(lines.size(), 107u);
    EXPECT_NEAR(numbers_of(lines[0], 1).at(0), t.fs_hz, 1e-12);
    const ButterworthDesign d = design_zero_lag_butterworth(order, cutoff, t.fs_hz);
    double max_diff_cm = 0.0;
    for (Eigen::Index c = 0; c < 16; ++c) {
      const Eigen::VectorXd y = filtfilt(d, t.xy_cm.col(c));
      for (Eigen::Index r = 0; r < 106; ++r) {
        const double ref = numbers_of(lines[static_cast<std::size_t>(r) + 1]).at(static_cast<std::size_t>(c));
        max_diff_cm = std::max(max_diff_cm, std::abs(y[r] - ref));
      }
    }
    // The brief's tolerance: 1e-9 (cm, values up to 290 cm). Measured differences are rounding.
    EXPECT_LT(max_diff_cm, 1e-9);
    std::printf("[ winter  ] order %d, %g Hz: max |kinelab - scipy.filtfilt| = %.3g cm\n", order, cutoff, max_diff_cm);
  }
}

TEST(FilterButterworthFiltfilt, GapsSplitTheSignalIntoRunsFilteredSeparately) {
  KINELAB_REQUIRE_SHARED_DATA(file, "kinematics/WinterTableA1.txt");
  const WinterTable t = read_winter_table(file);
  const ButterworthDesign d = design_zero_lag_butterworth(4, 6.0, t.fs_hz);
  ASSERT_EQ(d.pad_samples(), 9);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Right toe Y with gaps: runs [0, 30) long, [35, 40) short (5 <= pad 9), [41, 42) single,
  // [43, 106) long.
  Eigen::VectorXd x = t.xy_cm.col(15);
  for (Eigen::Index i : {30, 31, 32, 33, 34, 40, 42}) x[i] = nan;
  FiltfiltStats stats;
  const Eigen::VectorXd y = filtfilt(d, x, &stats);
  EXPECT_EQ(stats.runs, 4);
  EXPECT_EQ(stats.short_runs, 2);  // the 5-sample run and the single sample
  EXPECT_EQ(stats.missing, 7);
  for (Eigen::Index i : {30, 31, 32, 33, 34, 40, 42}) EXPECT_TRUE(std::isnan(y[i])) << i;
  EXPECT_EQ(y[41], x[41]);  // a single sample is returned unchanged

  struct Run {
    Eigen::Index begin, length;
  };
  for (const Run run : {Run{0, 30}, Run{35, 5}, Run{43, 63}}) {
    SCOPED_TRACE("run at " + std::to_string(run.begin));
    const Eigen::VectorXd alone = filtfilt(d, x.segment(run.begin, run.length));
    // Exactly the run filtered on its own: nothing crosses a gap.
    for (Eigen::Index i = 0; i < run.length; ++i) EXPECT_EQ(y[run.begin + i], alone[i]);
    // And scipy on the run alone; a short run with padlen = length - 1.
    kinelab::test::TempDir tmp;
    write_table(tmp / "run.txt", Eigen::MatrixXd(x.segment(run.begin, run.length)));
    std::vector<std::string> args{"filtfilt", "4", "6", exact(t.fs_hz), (tmp / "run.txt").string()};
    if (run.length <= d.pad_samples()) args.push_back(std::to_string(run.length - 1));
    const auto lines = run_scipy_reference(args);
    ASSERT_EQ(lines.size(), static_cast<std::size_t>(run.length));
    for (Eigen::Index i = 0; i < run.length; ++i)
      EXPECT_NEAR(y[run.begin + i], numbers_of(lines[static_cast<std::size_t>(i)]).at(0), 1e-9);
  }
}

TEST(FilterButterworthFiltfilt, StridedColumnsGiveTheSameResult) {
  // A coordinate column of a row-major Points3D matrix is a strided view.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(200, 3);
  for (Eigen::Index i = 0; i < 200; ++i) m.row(i) << std::sin(0.1 * i), std::cos(0.05 * i), 0.01 * i * i;
  const ButterworthDesign d = design_zero_lag_butterworth(4, 8.0, 100.0);
  for (Eigen::Index c = 0; c < 3; ++c) {
    const Eigen::VectorXd contiguous = m.col(c);
    EXPECT_EQ(filtfilt(d, m.col(c)), filtfilt(d, contiguous));
  }
}

}  // namespace
