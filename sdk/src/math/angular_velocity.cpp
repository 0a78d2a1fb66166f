// Angular velocity from Euler-angle rates (eqs 18–19) and from ω̂ = Rᵀ Ṙ.
#include "kinelab/math/angular_velocity.hpp"

#include <limits>

#include "kinelab/math/central_difference.hpp"
#include "kinelab/math/rotation.hpp"

namespace kinelab::math {

Eigen::Matrix3d euler_rate_matrix(EulerSequence sequence, const Eigen::Vector3d& angles_rad) {
  const auto axes = sequence_axes(sequence);
  const Eigen::Matrix3d r2 = rotation_about(axes[1], angles_rad[1]);
  const Eigen::Matrix3d r3 = rotation_about(axes[2], angles_rad[2]);
  Eigen::Matrix3d pi;
  // Columns: the three rotation axes written in the body frame (eq. 19 for XYX).
  pi.col(0) = (r2 * r3).transpose() * unit_vector(axes[0]);
  pi.col(1) = r3.transpose() * unit_vector(axes[1]);
  pi.col(2) = unit_vector(axes[2]);
  return pi;
}

Eigen::Vector3d angular_velocity_from_euler_rates(EulerSequence sequence, const Eigen::Vector3d& angles_rad,
                                                  const Eigen::Vector3d& rates_rad_s) {
  return euler_rate_matrix(sequence, angles_rad) * rates_rad_s;  // eq. 18
}

Eigen::Vector3d angular_velocity_from_rotation_rate(const Eigen::Matrix3d& r, const Eigen::Matrix3d& r_dot) {
  return vee(r.transpose() * r_dot);
}

std::vector<Eigen::Vector3d> angular_velocity_series(const std::vector<Eigen::Matrix3d>& r, double step_s) {
  const Eigen::Index n = static_cast<Eigen::Index>(r.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Entry series, frames × 9 (column-major, so each entry's series is contiguous).
  Eigen::MatrixXd entries(n, 9);
  for (Eigen::Index f = 0; f < n; ++f) {
    const Eigen::Matrix3d& m = r[static_cast<std::size_t>(f)];
    const bool valid = m.allFinite();
    for (int e = 0; e < 9; ++e) entries(f, e) = valid ? m(e % 3, e / 3) : nan;
  }
  Eigen::MatrixXd rates(n, 9);
  for (int e = 0; e < 9; ++e) rates.col(e) = central_difference(entries.col(e), step_s);
  std::vector<Eigen::Vector3d> omega(static_cast<std::size_t>(n), Eigen::Vector3d::Constant(nan));
  for (Eigen::Index f = 0; f < n; ++f) {
    Eigen::Matrix3d r_dot;
    for (int e = 0; e < 9; ++e) r_dot(e % 3, e / 3) = rates(f, e);
    if (r_dot.allFinite()) omega[static_cast<std::size_t>(f)] = angular_velocity_from_rotation_rate(r[static_cast<std::size_t>(f)], r_dot);
  }
  return omega;
}

}  // namespace kinelab::math
