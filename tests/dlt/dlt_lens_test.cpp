// The 16-parameter model: projection and undistortion against OpenCV's implementation of
// the same Brown–Conrady model, and recovery of synthetic lens distortion by calibrate_dlt.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <kinelab/math/dlt.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "synthetic_cameras.hpp"

namespace kinelab::test {
namespace {

/// A wide-angle camera close to the volume so points reach r ≈ 0.5 (normalised), with
/// distortion of a typical lens: up to ~25 px at the edge of the volume's image.
SyntheticCamera distorted_camera() {
  SyntheticCamera c = make_camera({3.0, 1.4, 1.2}, {0.0, 1.0, 0.0}, 800.0, 950.0, 548.0);
  c.lens << -0.21, 0.08, -0.012, 1.3e-3, -8e-4;  // k1, k2, k3, p1, p2
  return c;
}

cv::Mat to_cv(const Eigen::MatrixXd& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int i = 0; i < out.rows; ++i)
    for (int j = 0; j < out.cols; ++j) out.at<double>(i, j) = m(i, j);
  return out;
}

TEST(DltLensModel, ProjectionEqualsOpenCvProjectPoints) {
  const SyntheticCamera cam = distorted_camera();
  const CameraCalibration cal = cam.calibration("wide", true);
  const Eigen::Matrix3Xd x = random_points(200, 21);
  std::vector<cv::Point3d> object;
  for (Eigen::Index i = 0; i < x.cols(); ++i) object.emplace_back(x(0, i), x(1, i), x(2, i));
  cv::Mat rvec;
  cv::Rodrigues(to_cv(cam.r), rvec);
  const cv::Mat dist = (cv::Mat_<double>(1, 5) << cam.lens[0], cam.lens[1], cam.lens[3], cam.lens[4], cam.lens[2]);
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, rvec, to_cv(cam.t), to_cv(cam.k), dist, image);
  double worst = 0.0, largest_shift = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Eigen::Vector2d p = dlt::project(cal, x.col(i));
    worst = std::max(worst, (p - Eigen::Vector2d(image[i].x, image[i].y)).norm());
    largest_shift = std::max(largest_shift, (p - dlt::project_ideal(cal.dlt, x.col(i))).norm());
  }
  std::printf("max |kinelab - cv::projectPoints| = %.2e px (distortion up to %.1f px)\n", worst, largest_shift);
  // Same formula in double precision on coordinates of ~1000 px: agreement to rounding
  // (~1e-12 px); 1e-8 px allows for the different order of operations (Rodrigues, K from L).
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(largest_shift, 10.0);  // the test really exercises the lens terms
}

TEST(DltLensModel, UndistortInvertsDistortAndMatchesOpenCv) {
  const SyntheticCamera cam = distorted_camera();
  const dlt::LensModel lens = dlt::make_lens_model(cam.calibration("wide", true));
  // Observed points = distorted images of ideal points up to r = 1 (normalised; the corners
  // of a 1600 x 1600 px field here): the range where this lens polynomial is invertible.
  std::vector<cv::Point2d> observed;
  std::vector<Eigen::Vector2d> ideal_truth;
  for (double x = -1.0; x <= 1.0; x += 0.1)
    for (double y = -0.7; y <= 0.7; y += 0.1) {
      const Eigen::Vector2d ideal(lens.u0_px + lens.du_px * x, lens.v0_px + lens.dv_px * y);
      const Eigen::Vector2d o = dlt::distort(lens, ideal);
      ideal_truth.push_back(ideal);
      observed.emplace_back(o.x(), o.y());
    }
  std::vector<cv::Point2d> cv_ideal;
  const cv::Mat dist = (cv::Mat_<double>(1, 5) << cam.lens[0], cam.lens[1], cam.lens[3], cam.lens[4], cam.lens[2]);
  cv::undistortPoints(observed, cv_ideal, to_cv(cam.k), dist, cv::noArray(), to_cv(cam.k),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 500, 1e-15));
  double round_trip = 0.0, vs_cv = 0.0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    const Eigen::Vector2d ideal = dlt::undistort(lens, Eigen::Vector2d(observed[i].x, observed[i].y));
    round_trip = std::max(round_trip, (ideal - ideal_truth[i]).norm());
    vs_cv = std::max(vs_cv, (ideal - Eigen::Vector2d(cv_ideal[i].x, cv_ideal[i].y)).norm());
  }
  std::printf("undistort: max error %.2e px, vs cv::undistortPoints %.2e px (%zu points)\n", round_trip, vs_cv,
              observed.size());
  // Newton stops at a step below 1e-12 px and converges quadratically: exact to ~1e-10 px.
  // OpenCV iterates a fixed point (linear convergence) for up to 500 iterations here; it
  // reaches ~1e-12 px on this field, 1e-6 px allows for slower convergence near the edge.
  EXPECT_LT(round_trip, 1e-9);
  EXPECT_LT(vs_cv, 1e-6);
  // Far outside that range (r_d = 1.7 exceeds the polynomial's maximum 1.37) there is no
  // ideal point: NaN, not a wrong one.
  const Eigen::Vector2d outside(lens.u0_px + 1.5 * lens.du_px, lens.v0_px + 0.8 * lens.dv_px);
  EXPECT_TRUE(dlt::undistort(lens, outside).array().isNaN().all());
}

TEST(DltLensCalibration, SixteenParametersRecoverNoiseFreeDistortion) {
  const SyntheticCamera cam = distorted_camera();
  const Eigen::Matrix3Xd control = random_points(80, 31);
  const Eigen::Matrix2Xd uv = project_all(cam, control, true);
  const auto f11 = dlt::calibrate_dlt(control, uv, dlt_options(11));
  const auto f16 = dlt::calibrate_dlt(control, uv, dlt_options(16));
  std::printf("11 parameters: RMS %.3f px; 16 parameters: RMS %.2e px after %d iterations, condition %.3g\n",
              f11.camera.rms_residual_px, f16.camera.rms_residual_px, f16.iterations, f16.camera.condition_number);
  std::printf("lens terms %.6g %.6g %.6g %.6g %.6g (true %.6g %.6g %.6g %.6g %.6g)\n", f16.camera.lens[0],
              f16.camera.lens[1], f16.camera.lens[2], f16.camera.lens[3], f16.camera.lens[4], cam.lens[0], cam.lens[1],
              cam.lens[2], cam.lens[3], cam.lens[4]);
  EXPECT_GT(f11.camera.rms_residual_px, 1.0);  // the linear model cannot absorb the distortion
  EXPECT_TRUE(f16.converged);
  EXPECT_EQ(f16.camera.parameters, 16);
  // Exact data and a consistent model: Levenberg–Marquardt converges to the generating
  // parameters; the Jacobian's condition number (~1e4-1e5, k1..k3 correlate) times rounding
  // (1e-16) bounds the error near 1e-11. 1e-8 keeps a margin of 1000.
  EXPECT_LT(f16.camera.rms_residual_px, 1e-8);
  EXPECT_LT(coefficient_relative_error(f16.camera.dlt, cam.dlt), 1e-8);
  EXPECT_LT((f16.camera.lens - cam.lens).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(DltLensCalibration, SixteenParameterResidualDropsToTheNoiseLevel) {
  const SyntheticCamera cam = distorted_camera();
  const int n = 100;
  const double sigma = 0.25;
  const Eigen::Matrix3Xd control = random_points(n, 41);
  std::mt19937 rng(43);
  const Eigen::Matrix2Xd uv = project_all(cam, control, true, sigma, &rng);
  const auto f11 = dlt::calibrate_dlt(control, uv, dlt_options(11));
  const auto f16 = dlt::calibrate_dlt(control, uv, dlt_options(16));
  // The sum of squared residuals of a least-squares fit of p = 16 parameters to 2n
  // observations with noise σ is σ² χ²(2n − p) (to first order for this smooth model), so
  // RMS² (per point, u and v together) = σ² χ²(2n − p) / n. Band: χ² within 4 of its
  // standard deviations √(2(2n − p)) of its mean 2n − p.
  const double dof = 2.0 * n - 16.0, sd = std::sqrt(2.0 * dof);
  const double lo = sigma * std::sqrt((dof - 4 * sd) / n), hi = sigma * std::sqrt((dof + 4 * sd) / n);
  std::printf("noise %.2f px: 11-parameter RMS %.3f px, 16-parameter RMS %.4f px (expected %.4f, band %.4f-%.4f)\n",
              sigma, f11.camera.rms_residual_px, f16.camera.rms_residual_px, sigma * std::sqrt(dof / n), lo, hi);
  EXPECT_GT(f16.camera.rms_residual_px, lo);
  EXPECT_LT(f16.camera.rms_residual_px, hi);
  EXPECT_GT(f11.camera.rms_residual_px, 2.0 * hi);  // far above the noise without lens terms
  // The fitted model predicts new points in the volume: the prediction error of a
  // least-squares fit of p = 16 parameters to n = 100 points has RMS ≈ σ √(p/n) = 0.1 px
  // (the lens terms individually correlate, k1 alone is only known to ~0.03, but their sum is
  // determined); 0.5σ bounds it, against ~1.5 px for the 11-parameter model.
  const Eigen::Matrix3Xd test = random_points(500, 47);
  double e11 = 0.0, e16 = 0.0;
  for (Eigen::Index i = 0; i < test.cols(); ++i) {
    const Eigen::Vector2d truth = cam.observe(test.col(i), true);
    e11 += (dlt::project(f11.camera, test.col(i)) - truth).squaredNorm();
    e16 += (dlt::project(f16.camera, test.col(i)) - truth).squaredNorm();
  }
  e11 = std::sqrt(e11 / 500.0);
  e16 = std::sqrt(e16 / 500.0);
  std::printf("prediction RMS on 500 new points: 11 parameters %.3f px, 16 parameters %.3f px\n", e11, e16);
  EXPECT_LT(e16, 0.5 * sigma);
  EXPECT_GT(e11, 4.0 * e16);
}

TEST(DltLensCalibration, UnitsDoNotChangeTheLensTerms) {
  const SyntheticCamera cam = distorted_camera();
  const Eigen::Matrix3Xd control = random_points(60, 51);
  std::mt19937 rng(53);
  const Eigen::Matrix2Xd uv = project_all(cam, control, true, 0.3, &rng);
  const auto m = dlt::calibrate_dlt(control, uv, dlt_options(16));
  const auto mm = dlt::calibrate_dlt(1000.0 * control, uv, dlt_options(16));
  // Both problems are identical after normalisation; LM takes the same steps up to rounding
  // and stops at the same minimum (converged to ~1e-13 relative).
  EXPECT_LT((mm.camera.lens - m.camera.lens).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(coefficient_relative_error(dlt::rescale_object_units(mm.camera.dlt, 1e-3), m.camera.dlt), 1e-9);
}

}  // namespace
}  // namespace kinelab::test
