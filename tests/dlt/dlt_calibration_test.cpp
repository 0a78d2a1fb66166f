// 11-parameter DLT calibration against synthetic cameras whose coefficients are known
// exactly (built from K, R, t, not by kinelab), and the coefficient conversions.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <kinelab/math/dlt.hpp>

#include "synthetic_cameras.hpp"

namespace kinelab::test {
namespace {

TEST(DltCalibration, NoiseFreeReproducesGeneratingCoefficients) {
  const auto cams = four_cameras();
  const Eigen::Matrix3Xd control = random_points(30, 11);
  for (std::size_t c = 0; c < cams.size(); ++c) {
    const auto fit =
        dlt::calibrate_dlt(control, project_all(cams[c], control), dlt_options(11, "cam" + std::to_string(c)));
    const double err = coefficient_relative_error(fit.camera.dlt, cams[c].dlt);
    std::printf("camera %zu: coefficient relative error %.2e, RMS residual %.2e px, condition %.1f\n", c, err,
                fit.camera.rms_residual_px, fit.camera.condition_number);
    // Exact data: the SVD null vector is exact up to rounding amplified by the condition
    // number (~10 here), i.e. ~1e-14; 1e-9 is the required agreement.
    EXPECT_LT(err, 1e-9);
    EXPECT_LT(fit.camera.rms_residual_px, 1e-9);
    EXPECT_EQ(fit.camera.points_used, 30);
    EXPECT_EQ(fit.camera.parameters, 11);
    EXPECT_GT(fit.camera.condition_number, 1.0);
    EXPECT_LT(fit.camera.condition_number, 1e4);
  }
}

TEST(DltCalibration, MetresCentimetresMillimetresGiveTheSameCoefficients) {
  // With image noise the solution is a genuine least-squares compromise, so this checks the
  // normalisation, not just exactness. Hartley normalisation makes the normalised systems of
  // the three unit choices identical except for the rounding of the scaled inputs (~1e-16),
  // amplified by the condition number (~10): 1e-12 leaves a wide margin.
  const auto cams = four_cameras();
  const Eigen::Matrix3Xd control_m = random_points(20, 5);
  std::mt19937 rng(3);
  for (const auto& cam : cams) {
    const Eigen::Matrix2Xd uv = project_all(cam, control_m, false, 0.7, &rng);
    const auto m = dlt::calibrate_dlt(control_m, uv);
    const auto cm = dlt::calibrate_dlt(control_m * 100.0, uv);
    const auto mm = dlt::calibrate_dlt(control_m * 1000.0, uv);
    EXPECT_LT(coefficient_relative_error(dlt::rescale_object_units(cm.camera.dlt, 1.0 / 100.0), m.camera.dlt), 1e-12);
    EXPECT_LT(coefficient_relative_error(dlt::rescale_object_units(mm.camera.dlt, 1.0 / 1000.0), m.camera.dlt), 1e-12);
    EXPECT_NEAR(cm.camera.rms_residual_px, m.camera.rms_residual_px, 1e-12 * m.camera.rms_residual_px);
    EXPECT_NEAR(mm.camera.condition_number, m.camera.condition_number, 1e-9 * m.camera.condition_number);
    // And the noisy fit predicts new points: the prediction error of a least-squares fit
    // of p = 11 parameters to n = 20 points has RMS ≈ σ √(p/n) = 0.52 px; 2σ bounds it.
    const Eigen::Matrix3Xd test = random_points(200, 6);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < test.cols(); ++i)
      sum += (dlt::project_ideal(m.camera.dlt, test.col(i)) - cam.observe(test.col(i))).squaredNorm();
    EXPECT_LT(std::sqrt(sum / 200.0), 2.0 * 0.7);
  }
}

TEST(DltCalibration, ResidualIsTheRmsImageDistance) {
  const auto cam = four_cameras()[1];
  const Eigen::Matrix3Xd control = random_points(12, 8);
  std::mt19937 rng(9);
  const Eigen::Matrix2Xd uv = project_all(cam, control, false, 1.5, &rng);
  const auto fit = dlt::calibrate_dlt(control, uv);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < control.cols(); ++i) {
    const Eigen::Vector2d p = dlt::project_ideal(fit.camera.dlt, control.col(i));
    const double d = (p - uv.col(i)).norm();
    EXPECT_NEAR(fit.residual_px[i], d, 1e-9);
    sum += d * d;
  }
  EXPECT_NEAR(fit.camera.rms_residual_px, std::sqrt(sum / 12.0), 1e-9);
  // 12 points, 24 equations, 11 unknowns: E[RMS²] = 2σ²(24−11)/24; the RMS is between 0.3σ
  // and 2σ with overwhelming probability (chi-square, 13 dof).
  EXPECT_GT(fit.camera.rms_residual_px, 0.3 * 1.5);
  EXPECT_LT(fit.camera.rms_residual_px, 2.0 * 1.5);
}

TEST(DltCoefficients, ProjectionMatrixRoundTripsAndMatchesK_R_t) {
  const auto cam = four_cameras()[2];
  const Eigen::Matrix<double, 3, 4> p = dlt::projection_matrix(cam.dlt);
  EXPECT_LT((p - cam.p / cam.p(2, 3)).cwiseAbs().maxCoeff(),
            1e-12 * cam.p.cwiseAbs().maxCoeff() / std::abs(cam.p(2, 3)));
  EXPECT_EQ(dlt::coefficients_from_projection(p), cam.dlt);
  EXPECT_LT(coefficient_relative_error(dlt::coefficients_from_projection(-3.0 * p), cam.dlt), 1e-15);
  // Principal point and distances of L1..L11 are K's (a camera without skew).
  const dlt::LensModel m = dlt::make_lens_model(cam.dlt, dlt::LensTerms::Zero());
  EXPECT_NEAR(m.u0_px, cam.k(0, 2), 1e-9);
  EXPECT_NEAR(m.v0_px, cam.k(1, 2), 1e-9);
  EXPECT_NEAR(m.du_px, cam.k(0, 0), 1e-9);
  EXPECT_NEAR(m.dv_px, cam.k(1, 1), 1e-9);
}

TEST(DltCoefficients, ImageAxisConversionIsExact) {
  const auto cam = four_cameras()[0];
  const double h = 1080.0;
  // DLTdv 1-7 (bottom-left, 1-based) → kinelab: u = x − 1, v = H − y.
  const dlt::Coefficients dltdv =
      dlt::convert_image_axes(cam.dlt, 1.0, 1.0, -1.0, h);  // kinelab → DLTdv: x = u + 1, y = H − v
  const dlt::Coefficients back = dlt::convert_image_axes(dltdv, 1.0, -1.0, -1.0, h);
  EXPECT_LT(coefficient_relative_error(back, cam.dlt), 1e-14);
  const Eigen::Matrix3Xd x = random_points(50, 2);
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Eigen::Vector2d k = dlt::project_ideal(cam.dlt, x.col(i));
    const Eigen::Vector2d d = dlt::project_ideal(dltdv, x.col(i));
    EXPECT_NEAR(d.x(), k.x() + 1.0, 1e-9);
    EXPECT_NEAR(d.y(), h - k.y(), 1e-9);
  }
  // A change of object units.
  const dlt::Coefficients cm = dlt::rescale_object_units(cam.dlt, 100.0);
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    EXPECT_LT((dlt::project_ideal(cm, 100.0 * x.col(i)) - dlt::project_ideal(cam.dlt, x.col(i))).norm(), 1e-9);
}

}  // namespace
}  // namespace kinelab::test
