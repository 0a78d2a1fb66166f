// 11-parameter DLT calibration (Abdel-Aziz & Karara 1971, solved for L1..L11 from control points) with
// Hartley normalisation, plus the checks that refuse data which cannot calibrate a camera.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "dlt_calibration_internal.hpp"
#include "kinelab/error.hpp"
#include "kinelab/math/dlt.hpp"

namespace kinelab::dlt {
namespace detail {

std::string camera_prefix(const DltOptions& options) {
  return options.camera.empty() ? std::string() : "camera '" + options.camera + "': ";
}

HartleyFrames hartley_frames(const Eigen::Matrix3Xd& object, const Eigen::Matrix2Xd& image_px) {
  HartleyFrames f;
  const Eigen::Vector3d c3 = object.rowwise().mean();
  const double d3 = (object.colwise() - c3).colwise().norm().mean();
  const double s3 = std::sqrt(3.0) / d3;
  f.object.topLeftCorner<3, 3>() *= s3;
  f.object.topRightCorner<3, 1>() = -s3 * c3;
  const Eigen::Vector2d c2 = image_px.rowwise().mean();
  const double d2 = (image_px.colwise() - c2).colwise().norm().mean();
  // All image points equal (d2 = 0) cannot calibrate; the condition check reports it.
  const double s2 = d2 > 0.0 ? std::sqrt(2.0) / d2 : 1.0;
  f.image.topLeftCorner<2, 2>() *= s2;
  f.image.topRightCorner<2, 1>() = -s2 * c2;
  return f;
}

}  // namespace detail

namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string point_label(const DltOptions& options, Eigen::Index i) {
  if (static_cast<std::size_t>(i) < options.point_names.size())
    return "'" + options.point_names[static_cast<std::size_t>(i)] + "'";
  return "#" + std::to_string(i + 1);
}

void check_finite(const Eigen::Matrix3Xd& object, const Eigen::Matrix2Xd& image_px, const DltOptions& options) {
  if (object.cols() != image_px.cols())
    throw DataError(detail::camera_prefix(options) + std::to_string(object.cols()) + " control points but " +
                    std::to_string(image_px.cols()) + " image points; pass one image point per control point");
  for (Eigen::Index i = 0; i < object.cols(); ++i) {
    if (!object.col(i).allFinite())
      throw DataError(detail::camera_prefix(options) + "control point " + point_label(options, i) +
                      " has a non-finite object coordinate (X, Y, Z = " + number_text(object(0, i)) + ", " +
                      number_text(object(1, i)) + ", " + number_text(object(2, i)) +
                      "); give all three coordinates of every control point");
    if (!image_px.col(i).allFinite())
      throw DataError(detail::camera_prefix(options) + "control point " + point_label(options, i) +
                      " has a non-finite image coordinate (u, v = " + number_text(image_px(0, i)) + ", " +
                      number_text(image_px(1, i)) + "); leave points this view does not show out of the calibration");
  }
}

void check_count(Eigen::Index n, const DltOptions& options) {
  const Eigen::Index needed = options.parameters == 16 ? 8 : 6;
  if (n >= needed) return;
  std::string names;
  for (Eigen::Index i = 0; i < n; ++i) names += (i ? ", " : "") + point_label(options, i);
  throw DataError(detail::camera_prefix(options) + "only " + std::to_string(n) + " usable control point" +
                  (n == 1 ? "" : "s") + (n ? " (" + names + ")" : std::string()) + "; the " +
                  std::to_string(options.parameters) + "-parameter DLT needs at least " + std::to_string(needed) +
                  " (2 equations each for " + std::to_string(options.parameters) +
                  " unknowns); digitise more control points in this view");
}

/// Solves the normalised homogeneous system and returns the de-normalised projection matrix
/// (scaled so P(2,3) = 1) and σ₁/σ₁₁.
Eigen::Matrix<double, 3, 4> solve_linear(const Eigen::Matrix3Xd& object, const Eigen::Matrix2Xd& image_px,
                                         const detail::HartleyFrames& frames, const DltOptions& options,
                                         double& condition_number) {
  const Eigen::Index n = object.cols();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 12);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector4d x = frames.object * object.col(i).homogeneous();
    const Eigen::Vector3d u = frames.image * image_px.col(i).homogeneous();
    // Rows of P̃ x − u (P̃₃ x) = 0 (the DLT projection multiplied out).
    a.block<1, 4>(2 * i, 0) = x.transpose();
    a.block<1, 4>(2 * i, 8) = -u.x() * x.transpose();
    a.block<1, 4>(2 * i + 1, 4) = x.transpose();
    a.block<1, 4>(2 * i + 1, 8) = -u.y() * x.transpose();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  condition_number = s[10] > 0.0 ? s[0] / s[10] : std::numeric_limits<double>::infinity();
  if (!(condition_number <= options.max_condition_number))
    throw DataError(detail::camera_prefix(options) + "the calibration system is ill-conditioned: condition number " +
                    number_text(condition_number) + " of the normalised DLT system (limit " +
                    number_text(options.max_condition_number) +
                    "), so the control points do not determine the coefficients. The points are in a degenerate "
                    "configuration (e.g. all on one plane and one line through the camera, or on a twisted cubic "
                    "through it); use control points spread through the capture volume");
  const Eigen::VectorXd p = svd.matrixV().col(11);
  Eigen::Matrix<double, 3, 4> pn;
  pn << p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10], p[11];
  Eigen::Matrix<double, 3, 4> proj = frames.image.inverse() * pn * frames.object;
  // P(2,3) = 0 means the world origin is in the camera's focal plane; L1..L11 then do not exist.
  double max_w = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) max_w = std::max(max_w, std::abs(proj.row(2).dot(object.col(i).homogeneous())));
  if (!(std::abs(proj(2, 3)) > 1e-9 * max_w))
    throw DataError(detail::camera_prefix(options) +
                    "the origin of the control-point coordinates lies in the camera's focal plane (the plane "
                    "through the camera parallel to the image), which the 11 DLT coefficients cannot represent; "
                    "move the coordinate origin, e.g. to a control point in front of the camera");
  return proj / proj(2, 3);
}

}  // namespace

void check_not_coplanar(const Eigen::Matrix3Xd& object, const DltOptions& options) {
  const Eigen::Matrix3Xd centred = object.colwise() - object.rowwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  const Eigen::Vector3d s = svd.singularValues();
  if (s[0] > 0.0 && s[2] >= options.min_thickness_ratio * s[0]) return;
  const double ratio = s[0] > 0.0 ? s[2] / s[0] : 0.0;
  throw DataError(detail::camera_prefix(options) + "the " + std::to_string(object.cols()) +
                  " control points are coplanar: their spread off the best-fit plane is " + number_text(100.0 * ratio) +
                  " % of their extent (singular values of the centred points " + number_text(s[0]) + ", " +
                  number_text(s[1]) + ", " + number_text(s[2]) + "; at least " +
                  number_text(100.0 * options.min_thickness_ratio) + " % is needed). The " +
                  std::to_string(options.parameters) +
                  "-parameter DLT needs control points spread in depth: add points off that plane, e.g. a "
                  "second level of the calibration frame");
}

DltFit calibrate_dlt(const Eigen::Matrix3Xd& object, const Eigen::Matrix2Xd& image_px, const DltOptions& options) {
  if (options.parameters != 11 && options.parameters != 16)
    throw DataError(detail::camera_prefix(options) + "the DLT has 11 or 16 parameters, not " +
                    std::to_string(options.parameters));
  check_finite(object, image_px, options);
  check_count(object.cols(), options);
  check_not_coplanar(object, options);

  const detail::HartleyFrames frames = detail::hartley_frames(object, image_px);
  double condition_number = 0.0;
  const Eigen::Matrix<double, 3, 4> p = solve_linear(object, image_px, frames, options, condition_number);

  DltFit fit;
  if (options.parameters == 16) {
    fit = detail::refine_lens_terms(object, image_px, frames, p, options);
  } else {
    fit.camera.dlt = coefficients_from_projection(p);
    fit.camera.parameters = 11;
    fit.camera.condition_number = condition_number;
  }
  fit.camera.name = options.camera;
  fit.camera.points_used = static_cast<int>(object.cols());
  fit.residual_px.resize(object.cols());
  for (Eigen::Index i = 0; i < object.cols(); ++i)
    fit.residual_px[i] = reprojection_residual_px(fit.camera, object.col(i), image_px.col(i));
  fit.camera.rms_residual_px = std::sqrt(fit.residual_px.squaredNorm() / static_cast<double>(object.cols()));
  return fit;
}

}  // namespace kinelab::dlt
