// Winter's residual analysis: against a numpy/scipy implementation of the same method, the
// ~6 Hz Winter chose for his walking data, and a synthetic signal with known noise.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/math/residual_analysis.hpp>

#include "filter_test_data.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::math::residual_analysis;
using kinelab::math::ResidualAnalysis;
using namespace kinelab_filter_test;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TEST(FilterResidualAnalysis, MatchesAnIndependentScipyImplementation) {
  KINELAB_REQUIRE_SHARED_DATA(file, "kinematics/WinterTableA1.txt");
  const WinterTable t = read_winter_table(file);
  // A marker with X and Y together (as the stage treats a landmark) and one coordinate.
  for (const std::vector<Eigen::Index>& cols : std::vector<std::vector<Eigen::Index>>{{14, 15}, {9}, {0, 1}}) {
    std::vector<Eigen::VectorXd> channels;
    Eigen::MatrixXd m(t.xy_cm.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k) {
      channels.push_back(t.xy_cm.col(cols[k]));
      m.col(static_cast<Eigen::Index>(k)) = t.xy_cm.col(cols[k]);
    }
    SCOPED_TRACE(t.names[static_cast<std::size_t>(cols[0])]);
    const ResidualAnalysis ra = residual_analysis(channels, t.fs_hz);
    kinelab::test::TempDir tmp;
    write_table(tmp / "x.txt", m);
    const auto lines = run_scipy_reference({"residual", "4", "100", "0.3", "0.7", (tmp / "x.txt").string(), exact(t.fs_hz)});
    ASSERT_EQ(lines.size(), 99u + 2u);
    ASSERT_EQ(ra.cutoff_hz.size(), 99u);
    for (std::size_t i = 0; i < 99; ++i) {
      const auto fr = numbers_of(lines[i], 1);
      EXPECT_NEAR(ra.cutoff_hz[i], fr.at(0), 1e-12);
      EXPECT_NEAR(ra.residual[i], fr.at(1), 1e-9);  // cm; filtfilt agreement is ~1e-12
    }
    const auto line = numbers_of(lines[99], 1);
    EXPECT_NEAR(ra.noise_rms, line.at(0), 1e-9);
    EXPECT_NEAR(ra.noise_slope_per_hz, line.at(1), 1e-10);
    ASSERT_TRUE(ra.chosen_cutoff_hz.has_value()) << ra.failure;
    EXPECT_NEAR(*ra.chosen_cutoff_hz, numbers_of(lines[100], 1).at(0), 1e-6);
  }
}

TEST(FilterResidualAnalysis, ChoosesAboutSixHertzOnWinterWalkingData) {
  KINELAB_REQUIRE_SHARED_DATA(file, "kinematics/WinterTableA1.txt");
  const WinterTable t = read_winter_table(file);
  std::vector<double> per_coordinate, per_marker;
  for (Eigen::Index c = 0; c < 16; ++c) {
    const ResidualAnalysis ra = residual_analysis({t.xy_cm.col(c)}, t.fs_hz);
    ASSERT_TRUE(ra.chosen_cutoff_hz) << t.names[static_cast<std::size_t>(c)] << ": " << ra.failure;
    per_coordinate.push_back(*ra.chosen_cutoff_hz);
    std::printf("[ residual ] %-16s %.2f Hz (noise %.3f cm)\n", t.names[static_cast<std::size_t>(c)].c_str(),
                *ra.chosen_cutoff_hz, ra.noise_rms);
  }
  for (Eigen::Index c = 0; c < 16; c += 2) {
    const ResidualAnalysis ra = residual_analysis({t.xy_cm.col(c), t.xy_cm.col(c + 1)}, t.fs_hz);
    ASSERT_TRUE(ra.chosen_cutoff_hz) << ra.failure;
    per_marker.push_back(*ra.chosen_cutoff_hz);
    const std::string& x_name = t.names[static_cast<std::size_t>(c)];
    std::printf("[ residual ] marker %-14s X+Y %.2f Hz\n", x_name.substr(0, x_name.size() - 2).c_str(), *ra.chosen_cutoff_hz);
  }
  // Winter filtered these markers at 6 Hz. Residual analysis is per signal, so single
  // coordinates scatter (measured: the slow vertical rib-cage and hip traces 4.05-4.95 Hz,
  // the horizontal knee and foot traces up to 7.85 Hz; median 6.49 Hz, markers 6.46 Hz): the
  // typical choice must be Winter's within 1 Hz and none may be absurd (outside 3-9.5 Hz).
  EXPECT_NEAR(median(per_coordinate), 6.0, 1.0);
  EXPECT_NEAR(median(per_marker), 6.0, 1.0);
  for (double f : per_coordinate) {
    EXPECT_GT(f, 3.0);
    EXPECT_LT(f, 9.5);
  }
}

TEST(FilterResidualAnalysis, FindsTheNoiseLevelAndABandEdgeOnASyntheticSignal) {
  // Harmonics up to 5 Hz (a gait-like trajectory, metres) plus white noise of 2 mm, 200 Hz.
  const double fs = 200.0, sigma_m = 0.002;
  const Eigen::Index n = 2000;
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, sigma_m);
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ts = static_cast<double>(i) / fs;
    x[i] = 0.3 * std::sin(2 * std::numbers::pi * 1.0 * ts) + 0.1 * std::sin(2 * std::numbers::pi * 3.0 * ts + 1.0) +
           0.03 * std::sin(2 * std::numbers::pi * 5.0 * ts + 2.0) + noise(rng);
  }
  const ResidualAnalysis ra = residual_analysis({x}, fs);
  ASSERT_TRUE(ra.chosen_cutoff_hz) << ra.failure;
  std::printf("[ residual ] synthetic: %.2f Hz, noise estimate %.4f m (true %.4f)\n", *ra.chosen_cutoff_hz, ra.noise_rms,
              sigma_m);
  // The tail line of white noise extrapolates to about sigma at 0 Hz (Winter's premise; for
  // an ideal filter R_noise = sigma sqrt(1 - f/fN), whose chord over 0.3..0.7 fN meets 0 Hz
  // at 1.05 sigma): accept 0.9..1.2 sigma.
  EXPECT_GT(ra.noise_rms, 0.9 * sigma_m);
  EXPECT_LT(ra.noise_rms, 1.2 * sigma_m);
  // The cutoff must keep the 5 Hz harmonic (above 5 Hz) and stay well below the noise tail.
  EXPECT_GT(*ra.chosen_cutoff_hz, 5.0);
  EXPECT_LT(*ra.chosen_cutoff_hz, 15.0);
}

TEST(FilterResidualAnalysis, ReportsWhyItCannotChoose) {
  const ResidualAnalysis flat = residual_analysis({Eigen::VectorXd::Constant(100, 2.0)}, 100.0);
  EXPECT_FALSE(flat.chosen_cutoff_hz);
  EXPECT_FALSE(flat.failure.empty());
  Eigen::VectorXd short_runs = Eigen::VectorXd::LinSpaced(30, 0.0, 1.0);
  for (Eigen::Index i = 5; i < 30; i += 6) short_runs[i] = std::nan("");
  const ResidualAnalysis few = residual_analysis({short_runs}, 100.0);
  EXPECT_FALSE(few.chosen_cutoff_hz);
  EXPECT_NE(few.failure.find("too few samples"), std::string::npos) << few.failure;
  kinelab::math::ResidualAnalysisOptions bad;
  bad.tail_from = 0.8;
  bad.tail_to = 0.7;
  EXPECT_THROW(residual_analysis({Eigen::VectorXd::Zero(100)}, 100.0, bad), kinelab::Error);
}

}  // namespace
