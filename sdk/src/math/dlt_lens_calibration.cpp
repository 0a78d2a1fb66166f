// 16-parameter DLT: the 11 linear coefficients and the lens terms L12..L16 refined together
// by Levenberg–Marquardt on the pixel reprojection error, starting from the 11-parameter
// solution. The model is documented in kinelab/math/dlt.hpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <unsupported/Eigen/AutoDiff>

#include "dlt_calibration_internal.hpp"
#include "kinelab/error.hpp"
#include "kinelab/math/dlt.hpp"

namespace kinelab::dlt::detail {
namespace {

constexpr int kParams = 16;
using Vec16 = Eigen::Matrix<double, kParams, 1>;
using Mat16 = Eigen::Matrix<double, kParams, kParams>;
using AD = Eigen::AutoDiffScalar<Vec16>;

/// The parameters: θ0..θ10 are P̃ (the projection matrix in Hartley's normalised frames,
/// row-major, with P̃(2,3) fixed at 1), θ11..θ15 are L12..L16.
/// Predicted observed pixel, in the *normalised image frame*, of normalised object point `xn`.
template <class T>
void predict(const T* th, const Eigen::Vector4d& xn, T& ud, T& vd) {
  const T w = th[8] * xn[0] + th[9] * xn[1] + th[10] * xn[2] + xn[3];
  const T ui = (th[0] * xn[0] + th[1] * xn[1] + th[2] * xn[2] + th[3] * xn[3]) / w;
  const T vi = (th[4] * xn[0] + th[5] * xn[1] + th[6] * xn[2] + th[7] * xn[3]) / w;
  // Principal point and distances of P̃ (same formulas as make_lens_model; they are
  // invariant to the scale of P̃ and map to pixels by the similarity T₂⁻¹).
  const T m2 = th[8] * th[8] + th[9] * th[9] + th[10] * th[10];
  const T u0 = (th[0] * th[8] + th[1] * th[9] + th[2] * th[10]) / m2;
  const T v0 = (th[4] * th[8] + th[5] * th[9] + th[6] * th[10]) / m2;
  using std::sqrt;
  const T du = sqrt((th[0] * th[0] + th[1] * th[1] + th[2] * th[2]) / m2 - u0 * u0);
  const T dv = sqrt((th[4] * th[4] + th[5] * th[5] + th[6] * th[6]) / m2 - v0 * v0);
  const T xi = (ui - u0) / du, eta = (vi - v0) / dv;
  const T r2 = xi * xi + eta * eta;
  const T radial = 1.0 + r2 * (th[11] + r2 * (th[12] + r2 * th[13]));
  const T xd = xi * radial + 2.0 * th[14] * xi * eta + th[15] * (r2 + 2.0 * xi * xi);
  const T yd = eta * radial + th[14] * (r2 + 2.0 * eta * eta) + 2.0 * th[15] * xi * eta;
  ud = u0 + du * xd;
  vd = v0 + dv * yd;
}

struct Problem {
  std::vector<Eigen::Vector4d> xn;  // normalised object points
  std::vector<Eigen::Vector2d> un;  // normalised observed image points
  double to_px = 1.0;               // normalised image unit → px (1 / s₂)
};

/// Residuals (px) and their Jacobian at θ.
void evaluate(const Problem& pb, const Vec16& theta, Eigen::VectorXd& r, Eigen::MatrixXd& jac) {
  AD th[kParams];
  for (int j = 0; j < kParams; ++j) th[j] = AD(theta[j], kParams, j);
  const std::size_t n = pb.xn.size();
  for (std::size_t i = 0; i < n; ++i) {
    AD ud, vd;
    predict(th, pb.xn[i], ud, vd);
    const auto row = static_cast<Eigen::Index>(2 * i);
    r[row] = (ud.value() - pb.un[i].x()) * pb.to_px;
    r[row + 1] = (vd.value() - pb.un[i].y()) * pb.to_px;
    jac.row(row) = ud.derivatives().transpose() * pb.to_px;
    jac.row(row + 1) = vd.derivatives().transpose() * pb.to_px;
  }
}

double cost_at(const Problem& pb, const Vec16& theta) {
  double c = 0.0;
  for (std::size_t i = 0; i < pb.xn.size(); ++i) {
    double ud, vd;
    predict(theta.data(), pb.xn[i], ud, vd);
    const double du = (ud - pb.un[i].x()) * pb.to_px, dv = (vd - pb.un[i].y()) * pb.to_px;
    c += du * du + dv * dv;
  }
  return std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

DltFit refine_lens_terms(const Eigen::Matrix3Xd& object, const Eigen::Matrix2Xd& image_px, const HartleyFrames& frames,
                         const Eigen::Matrix<double, 3, 4>& p, const DltOptions& options) {
  Problem pb;
  const auto n = static_cast<std::size_t>(object.cols());
  pb.xn.resize(n);
  pb.un.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    pb.xn[i] = frames.object * object.col(c).homogeneous();
    pb.un[i] = (frames.image * image_px.col(c).homogeneous()).head<2>();
  }
  pb.to_px = 1.0 / frames.image(0, 0);

  // Start: the linear solution in the normalised frames, lens terms zero.
  Eigen::Matrix<double, 3, 4> pn = frames.image * p * frames.object.inverse();
  pn /= pn(2, 3);
  Vec16 theta = Vec16::Zero();
  for (int j = 0; j < 11; ++j) theta[j] = pn(j / 4, j % 4);

  const auto rows = static_cast<Eigen::Index>(2 * n);
  Eigen::VectorXd r(rows);
  Eigen::MatrixXd jac(rows, kParams);
  evaluate(pb, theta, r, jac);
  double cost = r.squaredNorm();
  double lambda = -1.0;
  DltFit fit;
  fit.converged = false;
  int it = 0;
  for (; it < options.max_iterations && !fit.converged; ++it) {
    const Mat16 h = jac.transpose() * jac;
    const Vec16 g = jac.transpose() * r;
    if (lambda < 0.0) lambda = 1e-3;
    const Vec16 diag = h.diagonal().cwiseMax(1e-12 * h.diagonal().maxCoeff());
    // Marquardt's damping: (H + λ diag H) δ = −g; raise λ until the cost decreases.
    for (;;) {
      Mat16 a = h;
      a.diagonal() += lambda * diag;
      const Vec16 step = -a.ldlt().solve(g);
      const Vec16 trial = theta + step;
      const double trial_cost = cost_at(pb, trial);
      if (trial_cost < cost) {
        const bool tiny_step = step.norm() <= 1e-13 * (theta.norm() + 1e-13);
        const bool tiny_gain = cost - trial_cost <= 1e-15 * cost;
        theta = trial;
        evaluate(pb, theta, r, jac);
        cost = r.squaredNorm();
        lambda = std::max(lambda / 3.0, 1e-15);
        if (tiny_step || tiny_gain || cost == 0.0) fit.converged = true;
        break;
      }
      lambda *= 10.0;
      if (lambda > 1e16) {  // no step lowers the cost any more: at the minimum to rounding
        fit.converged = true;
        break;
      }
    }
  }
  fit.iterations = it;

  // Identifiability of the 16 parameters: condition number of the column-scaled Jacobian.
  const Eigen::VectorXd col_norm = jac.colwise().norm().transpose();
  Eigen::MatrixXd scaled = jac;
  for (int j = 0; j < kParams; ++j) scaled.col(j) /= col_norm[j] > 0.0 ? col_norm[j] : 1.0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled);
  const Eigen::VectorXd s = svd.singularValues();
  const double condition = s[kParams - 1] > 0.0 ? s[0] / s[kParams - 1] : std::numeric_limits<double>::infinity();
  if (!(condition <= options.max_condition_number))
    throw DataError(camera_prefix(options) + "the 16-parameter system is ill-conditioned: condition number " +
                    number_text(condition) + " of the scaled Jacobian (limit " +
                    number_text(options.max_condition_number) +
                    "), so these control points do not determine the lens terms; spread control points over the "
                    "whole image, including its corners, or use the 11-parameter model");

  Eigen::Matrix<double, 3, 4> pt;
  for (int j = 0; j < 11; ++j) pt(j / 4, j % 4) = theta[j];
  pt(2, 3) = 1.0;
  fit.camera.dlt = coefficients_from_projection(frames.image.inverse() * pt * frames.object);
  fit.camera.lens = theta.tail<5>();
  fit.camera.parameters = 16;
  fit.camera.condition_number = condition;
  return fit;
}

}  // namespace kinelab::dlt::detail
