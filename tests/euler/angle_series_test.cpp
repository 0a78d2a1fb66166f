// Unwrapping (three full turns), continuous Euler tracks, interpolation of singular frames.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/math/angle_series.hpp>
#include <kinelab/math/euler.hpp>

namespace km = kinelab::math;
using km::SampleStatus;

namespace {
constexpr double kPi = std::numbers::pi;
}

TEST(Unwrap, ThreeFullTurnsBecomeContinuous) {
  const int n = 361;
  Eigen::VectorXd truth(n), wrapped(n);
  for (int f = 0; f < n; ++f) {
    truth[f] = 6 * kPi * f / (n - 1) + 0.2 * std::sin(0.05 * f);  // three turns, not uniform
    wrapped[f] = km::wrap_to_pi(truth[f]);
  }
  wrapped[100] = std::nan("");  // a missing sample is skipped and stays missing
  km::unwrap_angles(wrapped);
  for (int f = 0; f < n; ++f) {
    if (f == 100) {
      EXPECT_TRUE(std::isnan(wrapped[f]));
      continue;
    }
    EXPECT_NEAR(wrapped[f], truth[f] - truth[0] + km::wrap_to_pi(truth[0]), 1e-12) << f;
  }
  EXPECT_NEAR(wrapped[n - 1] - wrapped[0], 6 * kPi + 0.2 * std::sin(0.05 * (n - 1)), 1e-12);
}

TEST(ContinueEuler, FollowsTheMotionThroughTheMiddleAngleSingularity) {
  // Intrinsic XYX with Ψ(t) going through 0 (x axis sweeping past lab X): the canonical
  // angles bounce (Ψ ≥ 0) and Θ, Φ jump by π; the track keeps all three smooth.
  const auto s = km::EulerSequence::XYX;
  Eigen::Vector3d previous;
  for (int f = 0; f <= 40; ++f) {
    const Eigen::Vector3d truth(0.5 + 0.01 * f, 0.4 - 0.02 * f, -0.3 + 0.015 * f);  // Ψ: 0.4 -> −0.4
    const km::EulerAngles e = km::matrix_to_euler(s, km::euler_to_matrix(s, truth));
    if (f == 20) {  // Ψ = 0 exactly: locked, skip as a measured frame
      EXPECT_TRUE(e.gimbal_lock);
      continue;
    }
    const Eigen::Vector3d tracked = f == 0 ? e.angles_rad : km::continue_euler(s, previous, e.angles_rad);
    EXPECT_LT((tracked - truth).cwiseAbs().maxCoeff(), 1e-12) << f;
    if (f > 20) {
      EXPECT_GT(e.angles_rad[1], 0.0);  // the canonical middle angle bounced
    }
    previous = tracked;
  }
}

TEST(ContinueEuler, AddsTurnsForMultiTurnMotion) {
  const auto s = km::EulerSequence::ZXY;
  Eigen::Vector3d previous;
  for (int f = 0; f <= 300; ++f) {
    const Eigen::Vector3d truth(6 * kPi * f / 300.0, 0.3, -4 * kPi * f / 300.0);
    const Eigen::Vector3d c = km::matrix_to_euler(s, km::euler_to_matrix(s, truth)).angles_rad;
    const Eigen::Vector3d tracked = f == 0 ? c : km::continue_euler(s, previous, c);
    EXPECT_LT((tracked - truth).cwiseAbs().maxCoeff(), 1e-11) << f;
    previous = tracked;
  }
}

TEST(InterpolateSingular, LinearInsideRunsHoldAtEndsNeverAcrossMissing) {
  const double nan = std::nan("");
  Eigen::MatrixXd v(10, 1);
  v << 0.0, nan, nan, 3.0, 4.0, nan, 6.0, nan, 8.0, nan;
  std::vector<SampleStatus> st{SampleStatus::measured, SampleStatus::singular, SampleStatus::singular,
                               SampleStatus::measured, SampleStatus::singular, SampleStatus::missing,
                               SampleStatus::singular, SampleStatus::measured, SampleStatus::measured,
                               SampleStatus::singular};
  v(4, 0) = 77.0;  // a singular frame's own value is replaced when there are neighbours
  v(7, 0) = 7.0;
  const auto out = km::interpolate_singular(v, st);
  EXPECT_DOUBLE_EQ(v(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(v(2, 0), 2.0);
  EXPECT_DOUBLE_EQ(v(4, 0), 3.0);  // run end before a missing frame: hold the last measured
  EXPECT_TRUE(std::isnan(v(5, 0)));
  EXPECT_DOUBLE_EQ(v(6, 0), 7.0);  // run start after a missing frame: next measured, not 4
  EXPECT_DOUBLE_EQ(v(9, 0), 8.0);
  EXPECT_EQ(out[1], SampleStatus::singular);
  EXPECT_EQ(out[5], SampleStatus::missing);

  // A run without measured frames: finite values are kept, NaN ones become missing.
  Eigen::MatrixXd w(3, 1);
  w << 1.5, nan, 2.5;
  const auto out2 = km::interpolate_singular(
      w, {SampleStatus::singular, SampleStatus::singular, SampleStatus::singular});
  EXPECT_EQ(out2[0], SampleStatus::singular);
  EXPECT_EQ(out2[1], SampleStatus::missing);
  EXPECT_DOUBLE_EQ(w(2, 0), 2.5);
  EXPECT_THROW(km::interpolate_singular(w, {SampleStatus::measured}), kinelab::Error);
}

TEST(SummarizeStatus, NamesFramesAndCounts) {
  std::vector<SampleStatus> st(8, SampleStatus::measured);
  EXPECT_EQ(km::summarize_status(st, 0), "");
  st[2] = st[3] = SampleStatus::singular;
  st[6] = SampleStatus::missing;
  EXPECT_EQ(km::summarize_status(st, 100),
            "2 of 8 frames interpolated (flag 1): frames 102-103; 1 of 8 frames without a value (NaN, flag 2): "
            "frames 106");
  EXPECT_EQ(km::flag_value(SampleStatus::measured), 0.0);
  EXPECT_EQ(km::flag_value(SampleStatus::singular), 1.0);
  EXPECT_EQ(km::flag_value(SampleStatus::missing), 2.0);
}
