// Angular velocity: the paper's [π] (eq. 19), the body-frame convention, and the two routes
// (eq. 18 from angle rates, vee(Rᵀ Ṙ) from matrices) on smooth motion within the stated
// central-difference error bound.
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <kinelab/math/angular_velocity.hpp>
#include <kinelab/math/central_difference.hpp>
#include <kinelab/math/euler.hpp>
#include <kinelab/math/rotation.hpp>

#include "synthetic_motion.hpp"

namespace km = kinelab::math;
using km::EulerSequence;

using kinelab::test::Motion;
using kinelab::test::rotation_derivative;

TEST(AngularVelocity, PaperMatrixEq19) {
  // [π] of eq. 19 for the paper's XYX sequence, written out.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const double theta = u(rng), psi = u(rng), phi = u(rng);
    Eigen::Matrix3d paper;
    paper << std::cos(psi), 0, 1,                                   //
        std::sin(psi) * std::sin(phi), std::cos(phi), 0,            //
        std::sin(psi) * std::cos(phi), -std::sin(phi), 0;
    EXPECT_LT((km::euler_rate_matrix(EulerSequence::XYX, {theta, psi, phi}) - paper).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(AngularVelocity, RateMatrixIsTheBodyFrameVeeOfRtRdot) {
  // Independent derivation: Ṙ by the product rule, ω = vee(Rᵀ Ṙ) is the body-frame vector;
  // [π] q̇ must equal it for every sequence. The lab-frame vector is R ω.
  const Motion m{{0.3, 0.9, -0.4}, {0.8, 0.5, 1.2}, {2.0, 3.0, 5.0}, {0.1, 0.7, -0.3}};
  for (EulerSequence s : km::all_euler_sequences()) {
    double worst = 0.0;
    for (double t = 0.0; t < 2.0; t += 0.05) {
      const Eigen::Matrix3d r = rotation_derivative(s, m, t, 0);
      const Eigen::Matrix3d r_dot = rotation_derivative(s, m, t, 1);
      const Eigen::Matrix3d omega_hat = r.transpose() * r_dot;
      ASSERT_LT((omega_hat + omega_hat.transpose()).cwiseAbs().maxCoeff(), 1e-13);  // skew
      const Eigen::Vector3d body = km::vee(omega_hat);
      worst = std::max(worst, (km::angular_velocity_from_euler_rates(s, m.d(0, t), m.d(1, t)) - body).norm());
      worst = std::max(worst, (km::angular_velocity_from_rotation_rate(r, r_dot) - body).norm());
      // Lab frame: Ṙ Rᵀ = [R ω]×.
      EXPECT_LT((km::vee(r_dot * r.transpose()) - r * body).norm(), 1e-13);
    }
    EXPECT_LT(worst, 1e-13) << km::to_string(s);
  }
}

namespace {

struct RouteErrors {
  double euler_over_bound = 0.0;   // max over frames of |error| / bound, eq. 18 route
  double matrix_over_bound = 0.0;  // same, Rᵀ Ṙ route
  double max_euler_error = 0.0;    // rad/s, interior frames
  double max_matrix_error = 0.0;
  double max_route_difference = 0.0;  // |ω_eq18 − ω_R| over all frames
  double max_difference_over_bound = 0.0;
};

// Samples the motion at `fps` for `duration` s, differentiates both ways and compares with
// the exact body-frame ω and with the truncation bounds:
//   interior: |f'(t) − (f(t+h) − f(t−h)) / 2h| ≤ h²/6 · max_[t−h,t+h] |f'''|,
//   run ends (3-point one-sided): |error| ≤ h² · max_[t,t+2h] |f'''| (rigorous; the leading
//   term is h²/3 f'''). Eq. 18 route: |Δω_i| ≤ Σ_j |π_ij| |Δq̇_j|. Matrix route:
//   |Δω| ≤ ‖E‖_F / √2 with |E_ab| bounded entry-wise as above.
// The maxima of |f'''| over the stencil are taken on a 41-point grid with a 5 % margin.
RouteErrors compare_routes(EulerSequence s, const Motion& m, double fps, double duration) {
  const double h = 1.0 / fps;
  const int n = static_cast<int>(duration * fps) + 1;
  Eigen::MatrixXd q(n, 3);
  std::vector<Eigen::Matrix3d> r(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f) {
    q.row(f) = m.d(0, f * h).transpose();
    r[static_cast<std::size_t>(f)] = km::euler_to_matrix(s, m.d(0, f * h));
  }
  Eigen::MatrixXd q_dot(n, 3);
  for (int k = 0; k < 3; ++k) q_dot.col(k) = km::central_difference(q.col(k), h);
  const auto omega_r = km::angular_velocity_series(r, h);
  RouteErrors out;
  for (int f = 0; f < n; ++f) {
    const double t = f * h;
    const bool end = f == 0 || f == n - 1;
    const double lo = f == 0 ? t : f == n - 1 ? t - 2 * h : t - h;
    const double c = end ? 1.0 : 1.0 / 6.0;
    Eigen::Vector3d q3_max = Eigen::Vector3d::Zero();
    Eigen::Matrix3d r3_max = Eigen::Matrix3d::Zero();
    for (int g = 0; g <= 40; ++g) {
      const double tg = lo + 2 * h * g / 40.0;
      q3_max = q3_max.cwiseMax(m.d(3, tg).cwiseAbs());
      r3_max = r3_max.cwiseMax(rotation_derivative(s, m, tg, 3).cwiseAbs());
    }
    const Eigen::Vector3d dq_bound = 1.05 * c * h * h * q3_max;
    const Eigen::Matrix3d pi = km::euler_rate_matrix(s, m.d(0, t));
    const Eigen::Vector3d euler_bound = pi.cwiseAbs() * dq_bound;
    const double matrix_bound = 1.05 * c * h * h * r3_max.norm() / std::sqrt(2.0);

    const Eigen::Vector3d exact = km::angular_velocity_from_euler_rates(s, m.d(0, t), m.d(1, t));
    const Eigen::Vector3d eq18 = km::angular_velocity_from_euler_rates(s, q.row(f).transpose(), q_dot.row(f).transpose());
    const Eigen::Vector3d mat = omega_r[static_cast<std::size_t>(f)];
    const Eigen::Vector3d e18 = (eq18 - exact).cwiseAbs();
    for (int k = 0; k < 3; ++k) out.euler_over_bound = std::max(out.euler_over_bound, e18[k] / euler_bound[k]);
    out.matrix_over_bound = std::max(out.matrix_over_bound, (mat - exact).norm() / matrix_bound);
    if (!end) {
      out.max_euler_error = std::max(out.max_euler_error, e18.maxCoeff());
      out.max_matrix_error = std::max(out.max_matrix_error, (mat - exact).norm());
    }
    const double diff = (eq18 - mat).norm();
    out.max_route_difference = std::max(out.max_route_difference, diff);
    out.max_difference_over_bound =
        std::max(out.max_difference_over_bound, diff / (euler_bound.norm() + matrix_bound));
  }
  return out;
}

}  // namespace

TEST(AngularVelocity, BothRoutesAgreeWithinTheDifferentiationError) {
  // Smooth motion sampled at 100 Hz (h = 0.01 s), angles swinging up to ±1.2 rad at 0.3–0.8 Hz.
  const Motion m{{0.3, 1.1, -0.4}, {0.8, 0.5, 1.2}, {2.0, 3.0, 5.0}, {0.1, 0.7, -0.3}};
  for (EulerSequence s : {EulerSequence::XYX, EulerSequence::XYZ, EulerSequence::ZXY, EulerSequence::YXZ,
                          EulerSequence::ZYZ}) {
    const RouteErrors e = compare_routes(s, m, 100.0, 2.0);
    std::printf("%s @100 Hz: max interior error eq.18 %.3g rad/s, R^T R' %.3g rad/s; "
                "error/bound %.3f, %.3f; |eq18 - R| max %.3g rad/s (%.3f of the summed bound)\n",
                std::string(km::to_string(s)).c_str(), e.max_euler_error, e.max_matrix_error, e.euler_over_bound,
                e.matrix_over_bound, e.max_route_difference, e.max_difference_over_bound);
    EXPECT_LE(e.euler_over_bound, 1.0) << km::to_string(s);
    EXPECT_LE(e.matrix_over_bound, 1.0) << km::to_string(s);
    EXPECT_LE(e.max_difference_over_bound, 1.0) << km::to_string(s);
    // The bound is not vacuous: the error is a sizeable part of it somewhere.
    EXPECT_GT(e.euler_over_bound, 0.2) << km::to_string(s);
  }
}

TEST(AngularVelocity, ErrorIsSecondOrderInTheStep) {
  const Motion m{{0.3, 1.1, -0.4}, {0.8, 0.5, 1.2}, {2.0, 3.0, 5.0}, {0.1, 0.7, -0.3}};
  const RouteErrors coarse = compare_routes(EulerSequence::XYX, m, 100.0, 2.0);
  const RouteErrors fine = compare_routes(EulerSequence::XYX, m, 200.0, 2.0);
  const double ratio_euler = coarse.max_euler_error / fine.max_euler_error;
  const double ratio_matrix = coarse.max_matrix_error / fine.max_matrix_error;
  std::printf("halving h: error ratio eq.18 %.3f, R^T R' %.3f (h^2 predicts 4)\n", ratio_euler, ratio_matrix);
  EXPECT_NEAR(ratio_euler, 4.0, 0.4);
  EXPECT_NEAR(ratio_matrix, 4.0, 0.4);
}

TEST(AngularVelocity, MissingFramesSplitTheMatrixSeries) {
  std::vector<Eigen::Matrix3d> r;
  for (int f = 0; f < 10; ++f) r.push_back(km::rotation_about(km::Axis::z, 0.1 * f));
  r[4] = Eigen::Matrix3d::Constant(std::nan(""));
  const auto w = km::angular_velocity_series(r, 0.01);
  EXPECT_TRUE(std::isnan(w[4][2]));
  // Uniform rotation about z at 0.1 rad per 0.01 s = 10 rad/s; the sampled entries are
  // sin/cos of 10 t, so the differenced rate is 10 · sin(0.1)/0.1 in the interior.
  EXPECT_NEAR(w[2][2], 10.0 * std::sin(0.1) / 0.1, 1e-12);
  for (int f : {0, 1, 2, 3, 5, 6, 7, 8, 9}) {
    EXPECT_TRUE(std::isfinite(w[static_cast<std::size_t>(f)][2])) << f;
    EXPECT_NEAR(w[static_cast<std::size_t>(f)][2], 10.0, 0.05) << f;
    EXPECT_NEAR(w[static_cast<std::size_t>(f)][0], 0.0, 1e-12) << f;
  }
}
