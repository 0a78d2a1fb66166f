// DLT projection (Abdel-Aziz & Karara 1971), lens distortion (L12..L16) and coefficient conversions.
#include <cmath>
#include <limits>

#include "dlt_lens_inline.hpp"
#include "kinelab/error.hpp"
#include "kinelab/math/dlt.hpp"

namespace kinelab::dlt {

Eigen::Matrix<double, 3, 4> projection_matrix(const Coefficients& L) {
  Eigen::Matrix<double, 3, 4> p;
  p << L[0], L[1], L[2], L[3],  //
      L[4], L[5], L[6], L[7],   //
      L[8], L[9], L[10], 1.0;
  return p;
}

Coefficients coefficients_from_projection(const Eigen::Matrix<double, 3, 4>& p) {
  if (p(2, 3) == 0.0 || !std::isfinite(p(2, 3)))
    throw DataError(
        "projection matrix has P(3,4) = 0: the world origin is in the camera's focal plane, "
        "which 11 DLT coefficients cannot represent; move the coordinate origin");
  const Eigen::Matrix<double, 3, 4> q = p / p(2, 3);
  Coefficients L;
  L << q(0, 0), q(0, 1), q(0, 2), q(0, 3), q(1, 0), q(1, 1), q(1, 2), q(1, 3), q(2, 0), q(2, 1), q(2, 2);
  return L;
}

Coefficients rescale_object_units(const Coefficients& L, double scale) {
  Coefficients out = L;
  for (int i : {0, 1, 2, 4, 5, 6, 8, 9, 10}) out[i] = L[i] / scale;
  return out;
}

Coefficients convert_image_axes(const Coefficients& L, double au, double bu, double av, double bv) {
  // u' = au·u + bu = (au·(L1 X + L2 Y + L3 Z + L4) + bu·(L9 X + L10 Y + L11 Z + 1)) / (L9 X + ... + 1).
  Coefficients out = L;
  for (int i = 0; i < 3; ++i) {
    out[i] = au * L[i] + bu * L[8 + i];
    out[4 + i] = av * L[4 + i] + bv * L[8 + i];
  }
  out[3] = au * L[3] + bu;
  out[7] = av * L[7] + bv;
  return out;
}

LensModel make_lens_model(const Coefficients& L, const LensTerms& lens) {
  const double d2 = L[8] * L[8] + L[9] * L[9] + L[10] * L[10];
  if (!(d2 > 0.0) || !std::isfinite(d2))
    throw DataError(
        "DLT coefficients L9 = L10 = L11 = 0 (or not finite): not a perspective camera, so it has no "
        "principal point for the lens terms; recalibrate the camera");
  LensModel m;
  m.u0_px = (L[0] * L[8] + L[1] * L[9] + L[2] * L[10]) / d2;
  m.v0_px = (L[4] * L[8] + L[5] * L[9] + L[6] * L[10]) / d2;
  const double du2 = (L[0] * L[0] + L[1] * L[1] + L[2] * L[2]) / d2 - m.u0_px * m.u0_px;
  const double dv2 = (L[4] * L[4] + L[5] * L[5] + L[6] * L[6]) / d2 - m.v0_px * m.v0_px;
  if (!(du2 > 0.0) || !(dv2 > 0.0))
    throw DataError("DLT coefficients give a non-positive principal distance; they do not describe a camera");
  m.du_px = std::sqrt(du2);
  m.dv_px = std::sqrt(dv2);
  m.k1 = lens[0];
  m.k2 = lens[1];
  m.k3 = lens[2];
  m.p1 = lens[3];
  m.p2 = lens[4];
  m.active = true;
  return m;
}

LensModel make_lens_model(const CameraCalibration& camera) {
  if (camera.parameters != 16) return LensModel{};
  return make_lens_model(camera.dlt, camera.lens);
}

Eigen::Vector2d project_ideal(const Coefficients& L, const Eigen::Vector3d& xyz) {
  double u, v;
  if (!detail::project_ideal_inline(L, xyz.x(), xyz.y(), xyz.z(), u, v))
    return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  return {u, v};
}

Eigen::Vector2d distort(const LensModel& lens, const Eigen::Vector2d& ideal_px) {
  double u, v;
  detail::distort_inline(lens, ideal_px.x(), ideal_px.y(), u, v);
  return {u, v};
}

Eigen::Vector2d undistort(const LensModel& lens, const Eigen::Vector2d& observed_px) {
  double u, v;
  detail::undistort_inline(lens, observed_px.x(), observed_px.y(), u, v);
  return {u, v};
}

Eigen::Vector2d project(const CameraCalibration& camera, const Eigen::Vector3d& xyz) {
  return distort(make_lens_model(camera), project_ideal(camera.dlt, xyz));
}

double reprojection_residual_px(const CameraCalibration& camera, const Eigen::Vector3d& xyz,
                                const Eigen::Vector2d& observed_px) {
  return (project(camera, xyz) - observed_px).norm();
}

}  // namespace kinelab::dlt
