// Grood & Suntay (1983) joint coordinate system angles.
#include "kinelab/math/joint_coordinate_system.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace kinelab::math {

std::optional<Eigen::Vector3d> grood_suntay_angles(const Eigen::Matrix3d& proximal_axes,
                                                   const Eigen::Matrix3d& distal_axes,
                                                   double singular_threshold_rad) {
  if (!proximal_axes.allFinite() || !distal_axes.allFinite()) return std::nullopt;
  const Eigen::Vector3d e1 = proximal_axes.col(2);
  const Eigen::Vector3d e3 = distal_axes.col(1);
  const Eigen::Vector3d cross = e3.cross(e1);
  const double sin_angle = cross.norm();
  if (!(sin_angle > std::sin(std::max(singular_threshold_rad, 1e-12)))) return std::nullopt;
  const Eigen::Vector3d e2 = cross / sin_angle;
  const double alpha = std::atan2(e2.dot(proximal_axes.col(1)), e2.dot(proximal_axes.col(0)));
  const double beta = std::atan2(e3.dot(e1), sin_angle);
  const double gamma = std::atan2(e2.dot(distal_axes.col(2)), e2.dot(distal_axes.col(0)));
  return Eigen::Vector3d(alpha, beta, gamma);
}

}  // namespace kinelab::math
