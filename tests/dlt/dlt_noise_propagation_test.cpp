// With Gaussian image noise the 3D error of the triangulation matches the error propagated
// from the noise to first order.
//
// Formula. The estimator solves min Σ_c w_c ‖A_c X − b_c‖² (the DLT equations of Abdel-Aziz & Karara 1971, rows of camera c).
// At the true point the residual of camera c's u row is D_c (û_c − u_c), D_c = L9 X + L10 Y
// + L11 Z + 1, so a perturbation δ of the image coordinates moves the solution, to first
// order, by δX = J⁺ δ with
//     J⁺ = (Aᵀ W A)⁻¹ Aᵀ W D        (A = D J: J is the 2m × 3 Jacobian of the projections),
// the weighted pseudo-inverse of J. With independent noise of variance σ_c² per coordinate,
//     Cov(X̂) = J⁺ Σ J⁺ᵀ,  Σ = diag(σ_c²)    (J⁺ σ² J⁺ᵀ for equal noise).
//
// Test. N = 20000 Monte-Carlo trials, fixed seed. For δX ~ N(0, C):
//  - the mean squared error ‖δX‖² has mean tr C and variance 2 tr C², so its Monte-Carlo
//    mean is within 4 standard errors √(2 tr C² / N) ≤ 4 √(2/N) = 4 % of tr C;
//  - the mean Mahalanobis distance δXᵀ C⁻¹ δX (which checks the shape of C, not only its
//    trace) has mean 3 (χ² with 3 dof) and standard error √(6/N) (0.6 %).
// Second-order terms are O(σ/(f·extent)) ≈ 1e-3 relative here; 1 % is added to each band.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>
#include <kinelab/math/dlt.hpp>

#include "synthetic_cameras.hpp"

namespace kinelab::test {
namespace {

struct MonteCarlo {
  double mse_m2 = 0.0;            // mean ‖δX‖²
  double mahalanobis = 0.0;       // mean δXᵀ C⁻¹ δX
  double predicted_mse_m2 = 0.0;  // tr C
  double se_mse_m2 = 0.0;         // √(2 tr C² / N)
};

MonteCarlo run(const std::vector<SyntheticCamera>& cams, const std::vector<double>& sigma_px,
               const std::vector<double>& weights, const Eigen::Vector3d& x, int trials, std::uint32_t seed) {
  const std::size_t m = cams.size();
  // First-order covariance C = J⁺ Σ J⁺ᵀ, J⁺ = (AᵀWA)⁻¹ AᵀW D, at the true point.
  Eigen::MatrixXd a(2 * m, 3), w = Eigen::MatrixXd::Zero(2 * m, 2 * m), d = w, s = w;
  for (std::size_t c = 0; c < m; ++c) {
    const auto& L = cams[c].dlt;
    const Eigen::Vector2d uv = cams[c].observe(x);
    const double den = L[8] * x.x() + L[9] * x.y() + L[10] * x.z() + 1.0;
    const auto r = static_cast<Eigen::Index>(2 * c);
    a.row(r) << L[0] - uv.x() * L[8], L[1] - uv.x() * L[9], L[2] - uv.x() * L[10];
    a.row(r + 1) << L[4] - uv.y() * L[8], L[5] - uv.y() * L[9], L[6] - uv.y() * L[10];
    for (Eigen::Index k = r; k < r + 2; ++k) {
      w(k, k) = weights.empty() ? 1.0 : weights[c];
      d(k, k) = den;
      s(k, k) = sigma_px[c] * sigma_px[c];
    }
  }
  const Eigen::MatrixXd jplus = (a.transpose() * w * a).inverse() * a.transpose() * w * d;
  const Eigen::Matrix3d cov = jplus * s * jplus.transpose();
  const Eigen::Matrix3d cov_inv = cov.inverse();

  std::vector<dlt::TriangulationCamera> tc;
  for (const auto& c : cams) tc.push_back(dlt::make_triangulation_camera(c.calibration("c")));
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  MonteCarlo out;
  std::vector<double> uv(2 * m);
  for (int t = 0; t < trials; ++t) {
    for (std::size_t c = 0; c < m; ++c) {
      const Eigen::Vector2d p = cams[c].observe(x);
      uv[2 * c] = p.x() + sigma_px[c] * noise(rng);
      uv[2 * c + 1] = p.y() + sigma_px[c] * noise(rng);
    }
    const Eigen::Vector3d e = dlt::triangulate_point(tc, uv, weights).xyz - x;
    out.mse_m2 += e.squaredNorm();
    out.mahalanobis += e.dot(cov_inv * e);
  }
  out.mse_m2 /= trials;
  out.mahalanobis /= trials;
  out.predicted_mse_m2 = cov.trace();
  out.se_mse_m2 = std::sqrt(2.0 * (cov * cov).trace() / trials);
  return out;
}

void check(const MonteCarlo& mc, int trials, const char* what) {
  std::printf("%s: RMS 3D error %.4f mm, predicted %.4f mm; mean Mahalanobis %.4f (expected 3)\n", what,
              1000.0 * std::sqrt(mc.mse_m2), 1000.0 * std::sqrt(mc.predicted_mse_m2), mc.mahalanobis);
  EXPECT_NEAR(mc.mse_m2, mc.predicted_mse_m2, 4.0 * mc.se_mse_m2 + 0.01 * mc.predicted_mse_m2);
  EXPECT_NEAR(mc.mahalanobis, 3.0, 4.0 * std::sqrt(6.0 / trials) + 0.03);
}

TEST(DltNoisePropagation, EqualNoiseMatchesFirstOrderCovariance) {
  const auto cams = four_cameras();
  const int trials = 20000;
  const MonteCarlo mc = run(cams, {0.5, 0.5, 0.5, 0.5}, {}, {0.4, 1.3, -0.2}, trials, 7);
  check(mc, trials, "4 cameras, sigma 0.5 px");
}

TEST(DltNoisePropagation, TwoCamerasMatchFirstOrderCovariance) {
  const auto all = four_cameras();
  const int trials = 20000;
  const MonteCarlo mc = run({all[0], all[1]}, {1.0, 1.0}, {}, {-0.6, 0.4, 0.5}, trials, 8);
  check(mc, trials, "2 cameras, sigma 1 px");
}

TEST(DltNoisePropagation, WeightsOfInverseVarianceMatchWeightedCovariance) {
  // Unequal noise: weights 1/σ² make the estimator the (first-order) best linear one; the
  // same formula with W = Σ⁻¹ predicts its covariance, and it is smaller than unweighted.
  const auto cams = four_cameras();
  const std::vector<double> sigma = {0.3, 2.0, 0.5, 1.2};
  std::vector<double> w;
  for (double s : sigma) w.push_back(1.0 / (s * s));
  const int trials = 20000;
  const Eigen::Vector3d x(0.2, 0.8, 0.6);
  const MonteCarlo weighted = run(cams, sigma, w, x, trials, 9);
  const MonteCarlo plain = run(cams, sigma, {}, x, trials, 9);
  check(weighted, trials, "4 cameras, unequal noise, weights 1/sigma^2");
  check(plain, trials, "4 cameras, unequal noise, no weights");
  EXPECT_LT(weighted.predicted_mse_m2, plain.predicted_mse_m2);
}

}  // namespace
}  // namespace kinelab::test
