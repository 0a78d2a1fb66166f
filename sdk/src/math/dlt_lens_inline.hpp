#pragma once
// Inline lens-model and projection arithmetic shared by dlt_projection.cpp and the
// triangulation kernel (private to the SDK library; the public API is kinelab/math/dlt.hpp).
#include <cmath>
#include <limits>

#include "kinelab/math/dlt.hpp"

namespace kinelab::dlt::detail {

/// Ideal pixel of (x, y, z); returns false when the point is in the focal plane.
inline bool project_ideal_inline(const Coefficients& L, double x, double y, double z, double& u, double& v) {
  const double w = L[8] * x + L[9] * y + L[10] * z + 1.0;  // denominator of the DLT projection
  if (w == 0.0) return false;
  const double inv = 1.0 / w;
  u = (L[0] * x + L[1] * y + L[2] * z + L[3]) * inv;
  v = (L[4] * x + L[5] * y + L[6] * z + L[7]) * inv;
  return true;
}

/// Brown–Conrady distortion in normalised coordinates (see dlt.hpp): (ξ, η) → (ξ', η').
inline void distort_normalised(const LensModel& m, double xi, double eta, double& xd, double& yd) {
  const double r2 = xi * xi + eta * eta;
  const double radial = 1.0 + r2 * (m.k1 + r2 * (m.k2 + r2 * m.k3));
  xd = xi * radial + 2.0 * m.p1 * xi * eta + m.p2 * (r2 + 2.0 * xi * xi);
  yd = eta * radial + m.p1 * (r2 + 2.0 * eta * eta) + 2.0 * m.p2 * xi * eta;
}

/// Ideal pixel → observed pixel.
inline void distort_inline(const LensModel& m, double u, double v, double& ud, double& vd) {
  if (!m.active) {
    ud = u;
    vd = v;
    return;
  }
  double xd, yd;
  distort_normalised(m, (u - m.u0_px) / m.du_px, (v - m.v0_px) / m.dv_px, xd, yd);
  ud = m.u0_px + m.du_px * xd;
  vd = m.v0_px + m.dv_px * yd;
}

/// Observed pixel → ideal pixel by Newton's method on the 2x2 system distort(ξ, η) = (ξd, ηd),
/// started at the observed point, until the step is below 1e-12 px (at most 20 iterations).
/// Returns false (u, v NaN) when it does not converge: the observed point is outside the
/// range where the lens polynomial is invertible (beyond the calibrated field).
inline bool undistort_inline(const LensModel& m, double ud, double vd, double& u, double& v) {
  if (!m.active) {
    u = ud;
    v = vd;
    return true;
  }
  const double xt = (ud - m.u0_px) / m.du_px, yt = (vd - m.v0_px) / m.dv_px;
  const double tol = 1e-12 / (m.du_px > m.dv_px ? m.du_px : m.dv_px);
  double x = xt, y = yt;
  bool converged = false;
  for (int it = 0; it < 20 && !converged; ++it) {
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (m.k1 + r2 * (m.k2 + r2 * m.k3));
    const double dradial = m.k1 + r2 * (2.0 * m.k2 + 3.0 * r2 * m.k3);  // d radial / d r²
    const double fx = x * radial + 2.0 * m.p1 * x * y + m.p2 * (r2 + 2.0 * x * x) - xt;
    const double fy = y * radial + m.p1 * (r2 + 2.0 * y * y) + 2.0 * m.p2 * x * y - yt;
    // Jacobian of (ξ', η') with respect to (ξ, η) (symmetric: ∂ξ'/∂η = ∂η'/∂ξ).
    const double jxx = radial + 2.0 * x * x * dradial + 2.0 * m.p1 * y + 6.0 * m.p2 * x;
    const double jxy = 2.0 * x * y * dradial + 2.0 * m.p1 * x + 2.0 * m.p2 * y;
    const double jyy = radial + 2.0 * y * y * dradial + 6.0 * m.p1 * y + 2.0 * m.p2 * x;
    const double det = jxx * jyy - jxy * jxy;
    if (!(det > 0.0) || !std::isfinite(det)) break;  // fold of the distortion map
    const double dx = (jyy * fx - jxy * fy) / det;
    const double dy = (jxx * fy - jxy * fx) / det;
    x -= dx;
    y -= dy;
    converged = std::abs(dx) < tol && std::abs(dy) < tol;
  }
  if (!converged) {
    u = v = std::numeric_limits<double>::quiet_NaN();
    return false;
  }
  u = m.u0_px + m.du_px * x;
  v = m.v0_px + m.dv_px * y;
  return true;
}

}  // namespace kinelab::dlt::detail
