// Triangulation kernel: exactness on synthetic cameras, agreement with cv::triangulatePoints
// and with a direct QR least-squares solve, missing points, camera dropping, the batch API.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/QR>
#include <gtest/gtest.h>
#include <kinelab/error.hpp>
#include <kinelab/math/dlt.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "synthetic_cameras.hpp"

namespace kinelab::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<dlt::TriangulationCamera> prepare(const std::vector<SyntheticCamera>& cams, bool with_lens = false) {
  std::vector<dlt::TriangulationCamera> out;
  for (const auto& c : cams) out.push_back(dlt::make_triangulation_camera(c.calibration("c", with_lens)));
  return out;
}

std::vector<double> observe_point(const std::vector<SyntheticCamera>& cams, const Eigen::Vector3d& x,
                                  bool with_lens = false) {
  std::vector<double> uv;
  for (const auto& c : cams) {
    const Eigen::Vector2d p = c.observe(x, with_lens);
    uv.push_back(p.x());
    uv.push_back(p.y());
  }
  return uv;
}

TEST(DltTriangulation, NoiseFreeReconstructsPointsToRelative1e9) {
  const auto cams = four_cameras();
  const auto tc = prepare(cams);
  const Eigen::Matrix3Xd x = random_points(2000, 61);
  double worst = 0.0, worst_residual = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const auto r = dlt::triangulate_point(tc, observe_point(cams, x.col(i)), {});
    ASSERT_EQ(r.cameras_used, 4);
    worst = std::max(worst, (r.xyz - x.col(i)).norm() / x.col(i).norm());
    worst_residual = std::max(worst_residual, r.residual_px);
  }
  std::printf("4 exact cameras: worst relative 3D error %.2e, worst residual %.2e px\n", worst, worst_residual);
  // Exact data: the 3x3 normal equations (condition ~1e2) solve to ~1e-14 relative.
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_residual, 1e-8);
}

TEST(DltTriangulation, CalibratedFromControlPointsThenReconstructsToRelative1e9) {
  // The whole chain on exact data: calibrate every camera from 24 control points, then
  // reconstruct 500 other points with the calibrated (not the generating) coefficients.
  const auto cams = four_cameras();
  const Eigen::Matrix3Xd control = random_points(24, 71);
  std::vector<dlt::TriangulationCamera> tc;
  for (const auto& c : cams)
    tc.push_back(dlt::make_triangulation_camera(dlt::calibrate_dlt(control, project_all(c, control)).camera));
  const Eigen::Matrix3Xd x = random_points(500, 73);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    worst = std::max(
        worst, (dlt::triangulate_point(tc, observe_point(cams, x.col(i)), {}).xyz - x.col(i)).norm() / x.col(i).norm());
  std::printf("calibrated chain: worst relative 3D error %.2e\n", worst);
  EXPECT_LT(worst, 1e-9);
}

/// cv::triangulatePoints on two cameras' projection matrices built from L1..L11.
Eigen::Matrix3Xd opencv_triangulate(const SyntheticCamera& a, const SyntheticCamera& b, const Eigen::Matrix2Xd& uva,
                                    const Eigen::Matrix2Xd& uvb) {
  cv::Mat pa(3, 4, CV_64F), pb(3, 4, CV_64F);
  const Eigen::Matrix<double, 3, 4> ea = dlt::projection_matrix(a.dlt), eb = dlt::projection_matrix(b.dlt);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      pa.at<double>(i, j) = ea(i, j);
      pb.at<double>(i, j) = eb(i, j);
    }
  const int n = static_cast<int>(uva.cols());
  cv::Mat xa(2, n, CV_64F), xb(2, n, CV_64F), x4;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 2; ++k) {
      xa.at<double>(k, i) = uva(k, i);
      xb.at<double>(k, i) = uvb(k, i);
    }
  cv::triangulatePoints(pa, pb, xa, xb, x4);
  Eigen::Matrix3Xd out(3, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) out(k, i) = x4.at<double>(k, i) / x4.at<double>(3, i);
  return out;
}

TEST(DltTriangulation, EqualsOpenCvTriangulatePointsOnTwoViews) {
  const auto all = four_cameras();
  const std::vector<SyntheticCamera> cams = {all[0], all[1]};
  const auto tc = prepare(cams);
  const Eigen::Matrix3Xd x = random_points(1000, 81);
  for (const double sigma : {0.0, 1.0}) {
    std::mt19937 rng(83);
    const Eigen::Matrix2Xd uva = project_all(cams[0], x, false, sigma, &rng);
    const Eigen::Matrix2Xd uvb = project_all(cams[1], x, false, sigma, &rng);
    const Eigen::Matrix3Xd ref = opencv_triangulate(cams[0], cams[1], uva, uvb);
    double worst = 0.0, sum_diff2 = 0.0, sum_err2 = 0.0, worst_err = 0.0;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      const std::vector<double> uv = {uva(0, i), uva(1, i), uvb(0, i), uvb(1, i)};
      const auto r = dlt::triangulate_point(tc, uv, {});
      const double diff = (r.xyz - ref.col(i)).norm(), err = (r.xyz - x.col(i)).norm();
      worst = std::max(worst, diff);
      sum_diff2 += diff * diff;
      sum_err2 += err * err;
      worst_err = std::max(worst_err, err);
    }
    std::printf(
        "noise %.1f px: max |kinelab - cv::triangulatePoints| = %.2e m, RMS %.2e m; RMS error vs truth "
        "%.2e m (max %.2e m)\n",
        sigma, worst, std::sqrt(sum_diff2 / 1000.0), std::sqrt(sum_err2 / 1000.0), worst_err);
    if (sigma == 0.0) {
      // Both exact: they agree to rounding (~1e-15 m); 1e-6 m is the bound.
      EXPECT_LT(worst, 1e-6);
    } else {
      // With noise, the two estimators solve the same equations, inhomogeneously (X4 = 1)
      // and homogeneously (min ‖M X̃‖²/‖X̃‖²); their minimisers differ only at second order:
      // ∇(f/g) = 0 moves the point by H⁻¹ (f/g) ∇g with f = O(noise²). The difference is
      // therefore a small fraction of the error itself (≈ error²/‖X̃‖: 5e-3 m² / 1.5 m here,
      // a few % of it); assert RMS difference < 5 % of the RMS error, max < 10 % of the max.
      EXPECT_LT(std::sqrt(sum_diff2), 0.05 * std::sqrt(sum_err2));
      EXPECT_LT(worst, 0.1 * worst_err);
    }
  }
}

TEST(DltTriangulation, WeightedSolutionEqualsDirectQrLeastSquares) {
  const auto cams = four_cameras();
  const auto tc = prepare(cams);
  const std::vector<double> weights = {1.0, 4.0, 0.25, 2.0};
  std::mt19937 rng(91);
  std::normal_distribution<double> noise(0.0, 2.0);
  const Eigen::Matrix3Xd x = random_points(200, 93);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    std::vector<double> uv = observe_point(cams, x.col(i));
    for (auto& v : uv) v += noise(rng);
    // Reference: the 8x3 system of DLT equations (Abdel-Aziz & Karara 1971), rows scaled by √w, solved by Householder QR.
    Eigen::Matrix<double, 8, 3> a;
    Eigen::Matrix<double, 8, 1> b;
    for (int c = 0; c < 4; ++c) {
      const auto& L = cams[static_cast<std::size_t>(c)].dlt;
      const double u = uv[2 * c], v = uv[2 * c + 1], s = std::sqrt(weights[static_cast<std::size_t>(c)]);
      a.row(2 * c) << s * (L[0] - u * L[8]), s * (L[1] - u * L[9]), s * (L[2] - u * L[10]);
      b[2 * c] = s * (u - L[3]);
      a.row(2 * c + 1) << s * (L[4] - v * L[8]), s * (L[5] - v * L[9]), s * (L[6] - v * L[10]);
      b[2 * c + 1] = s * (v - L[7]);
    }
    const Eigen::Vector3d ref = a.colPivHouseholderQr().solve(b);
    worst = std::max(worst, (dlt::triangulate_point(tc, uv, weights).xyz - ref).norm());
  }
  // Normal equations vs QR on a system of condition ~1e2: ~1e-14 m apart.
  EXPECT_LT(worst, 1e-10);
}

TEST(DltTriangulation, SixteenParameterCamerasAreUndistortedFirst) {
  auto cams = four_cameras();
  cams[0].lens << -0.15, 0.04, 0.0, 5e-4, 2e-4;
  cams[2].lens << 0.08, -0.02, 0.005, -1e-3, 0.0;
  const auto tc = prepare(cams, true);
  const Eigen::Matrix3Xd x = random_points(500, 101);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const auto r = dlt::triangulate_point(tc, observe_point(cams, x.col(i), true), {});
    worst = std::max(worst, (r.xyz - x.col(i)).norm() / x.col(i).norm());
    EXPECT_LT(r.residual_px, 1e-6);
  }
  // Newton undistortion is exact to 1e-12 px; then as for linear cameras.
  EXPECT_LT(worst, 1e-9);
}

TEST(DltTriangulation, MissingAndTooFewCameras) {
  const auto cams = four_cameras();
  const auto tc = prepare(cams);
  const Eigen::Vector3d x(0.3, 1.2, -0.4);
  std::vector<double> uv = observe_point(cams, x);
  uv[0] = kNaN;  // camera 0 does not see it (u missing is enough)
  uv[5] = kNaN;  // camera 2 neither
  auto r = dlt::triangulate_point(tc, uv, {});
  EXPECT_EQ(r.cameras_used, 2);
  EXPECT_EQ(r.camera_mask, 0b1010u);
  EXPECT_LT((r.xyz - x).norm(), 1e-9);
  r = dlt::triangulate_point(tc, uv, {}, triangulation_options(3));
  EXPECT_EQ(r.cameras_used, 0);
  EXPECT_TRUE(std::isnan(r.xyz.x()) && std::isnan(r.residual_px));
  uv[2] = kNaN;  // one camera left
  r = dlt::triangulate_point(tc, uv, {});
  EXPECT_EQ(r.cameras_used, 0);
  EXPECT_TRUE(std::isnan(r.xyz.z()));
  // The same camera twice: parallel rays, the point is not determined.
  const std::vector<dlt::TriangulationCamera> twice = {tc[0], tc[0]};
  const Eigen::Vector2d p = cams[0].observe(x);
  const std::vector<double> same = {p.x(), p.y(), p.x(), p.y()};
  r = dlt::triangulate_point(twice, same, {});
  EXPECT_EQ(r.cameras_used, 0);
  EXPECT_THROW(dlt::triangulate_point(tc, std::vector<double>(6, 0.0), {}), DataError);
  EXPECT_THROW(dlt::triangulate_point(tc, uv, {}, triangulation_options(1)), DataError);
}

TEST(DltTriangulation, DropsTheCameraWithTheOutlier) {
  const auto cams = four_cameras();
  const auto tc = prepare(cams);
  const Eigen::Vector3d x(-0.5, 0.6, 0.7);
  for (int bad = 0; bad < 4; ++bad) {
    std::vector<double> uv = observe_point(cams, x);
    uv[2 * bad] += 25.0;  // a 25 px digitising error in one camera
    uv[2 * bad + 1] -= 10.0;
    const auto all = dlt::triangulate_point(tc, uv, {});
    EXPECT_EQ(all.cameras_used, 4);
    EXPECT_GT(all.residual_px, 5.0);
    const auto dropped = dlt::triangulate_point(tc, uv, {}, triangulation_options(2, 2.0));
    EXPECT_EQ(dropped.cameras_used, 3);
    EXPECT_EQ(dropped.camera_mask, 0b1111u & ~(1u << bad)) << "bad camera " << bad;
    EXPECT_LT(dropped.residual_px, 1e-8);
    EXPECT_LT((dropped.xyz - x).norm(), 1e-9);
    // min_cameras 4 forbids dropping: the point stays above the limit and is missing.
    const auto kept = dlt::triangulate_point(tc, uv, {}, triangulation_options(4, 2.0));
    EXPECT_EQ(kept.cameras_used, 0);
    EXPECT_TRUE(std::isnan(kept.xyz.x()));
  }
  // Two cameras cannot drop: above the limit means missing, below it the point stays.
  const std::vector<dlt::TriangulationCamera> two = {tc[0], tc[1]};
  std::vector<double> uv = observe_point({cams[0], cams[1]}, x);
  uv[0] += 8.0;
  uv[1] -= 6.0;
  const double r2 = dlt::triangulate_point(two, uv, {}).residual_px;
  ASSERT_GT(r2, 0.5);  // the error is not all along the epipolar line
  EXPECT_EQ(dlt::triangulate_point(two, uv, {}, triangulation_options(2, 0.5 * r2)).cameras_used, 0);
  EXPECT_EQ(dlt::triangulate_point(two, uv, {}, triangulation_options(2, 2.0 * r2)).cameras_used, 2);
}

TEST(DltTriangulation, TracksEqualPointByPointWithAnyThreadCount) {
  const auto cams = four_cameras();
  const auto tc = prepare(cams);
  const int frames = 3000;
  // Camera c has its own landmark order and lacks some landmarks; some points are missing.
  const std::vector<std::vector<int>> order = {{0, 1, 2, 3, 4}, {4, 3, 2, 1, 0}, {1, 0, 3, 2}, {2, 4, 0}};
  const int landmarks = 5;
  std::vector<FrameMatrix> uv(4);
  std::vector<dlt::TrackView> views(4);
  std::mt19937 rng(111);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Matrix3Xd x = random_points(frames * landmarks, 113);
  for (int c = 0; c < 4; ++c) {
    uv[c].resize(frames, 2 * static_cast<Eigen::Index>(order[c].size()));
    views[c].u_column.assign(landmarks, -1);
    for (std::size_t k = 0; k < order[c].size(); ++k) views[c].u_column[order[c][k]] = 2 * static_cast<Eigen::Index>(k);
    for (int f = 0; f < frames; ++f)
      for (std::size_t k = 0; k < order[c].size(); ++k) {
        const Eigen::Vector2d p =
            cams[c].observe(x.col(f * landmarks + order[c][k])) + Eigen::Vector2d(unit(rng) - 0.5, unit(rng) - 0.5);
        const bool missing = unit(rng) < 0.2;
        uv[c](f, 2 * k) = missing ? kNaN : p.x();
        uv[c](f, 2 * k + 1) = missing ? kNaN : p.y();
      }
    views[c].uv_px = uv[c].data();
    views[c].row_stride = uv[c].cols();
  }
  Points3D one, two;
  for (Points3D* p : {&one, &two}) {
    p->landmarks = {"a", "b", "c", "d", "e"};
    p->resize_missing(frames);
    // Garbage in every cell: triangulate_tracks must set each one (missing points included).
    p->xyz_m.setConstant(12345.0);
    p->residual_px.setConstant(-1.0);
    p->cameras_used.setConstant(77);
  }
  const dlt::TriangulationOptions options = triangulation_options(2, 0.6);
  dlt::triangulate_tracks(tc, views, {}, options, 1, one);
  dlt::triangulate_tracks(tc, views, {}, options, 2, two);
  int solved = 0;
  for (int f = 0; f < frames; ++f)
    for (int l = 0; l < landmarks; ++l) {
      std::vector<double> point(8, kNaN);
      for (int c = 0; c < 4; ++c)
        if (views[c].u_column[l] >= 0) {
          point[2 * c] = uv[c](f, views[c].u_column[l]);
          point[2 * c + 1] = uv[c](f, views[c].u_column[l] + 1);
        }
      const auto r = dlt::triangulate_point(tc, point, {}, options);
      ASSERT_EQ(one.cameras_used(f, l), r.cameras_used);
      if (r.cameras_used == 0) {
        EXPECT_FALSE(one.has(f, l));
        EXPECT_TRUE(std::isnan(one.residual_px(f, l)));
        continue;
      }
      ++solved;
      EXPECT_EQ(one.at(f, l), r.xyz);  // the same arithmetic, bit for bit
      EXPECT_EQ(one.residual_px(f, l), r.residual_px);
    }
  EXPECT_GT(solved, frames * landmarks / 2);
  EXPECT_TRUE(
      (one.xyz_m.array() == two.xyz_m.array() || (one.xyz_m.array().isNaN() && two.xyz_m.array().isNaN())).all());
  EXPECT_EQ(one.cameras_used, two.cameras_used);
}

}  // namespace
}  // namespace kinelab::test
