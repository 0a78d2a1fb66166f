// Elementary rotations and rotation about a vector (paper eqs 5–7 transposed, eq. 12).
#include "kinelab/math/rotation.hpp"

#include <cassert>
#include <cmath>

#include <Eigen/LU>


#include "kinelab/error.hpp"

namespace kinelab::math {

int axis_index(Axis axis) {
  switch (axis) {
    case Axis::x: return 0;
    case Axis::y: return 1;
    case Axis::z: return 2;
    case Axis::invalid: break;
  }
  throw Error("axis_index: invalid axis");
}

Eigen::Vector3d unit_vector(Axis axis) { return Eigen::Vector3d::Unit(axis_index(axis)); }

std::string_view to_string(Axis axis) {
  switch (axis) {
    case Axis::x: return "X";
    case Axis::y: return "Y";
    case Axis::z: return "Z";
    case Axis::invalid: break;
  }
  return "invalid";
}

std::optional<Axis> parse_axis(std::string_view text) {
  if (text == "X" || text == "x") return Axis::x;
  if (text == "Y" || text == "y") return Axis::y;
  if (text == "Z" || text == "z") return Axis::z;
  return std::nullopt;
}

Eigen::Matrix3d rotation_about(Axis axis, double angle_rad) {
  const int i = axis_index(axis);
  const int j = (i + 1) % 3;
  const int k = (i + 2) % 3;
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  r(i, i) = 1.0;
  r(j, j) = c;
  r(k, k) = c;
  r(j, k) = -s;
  r(k, j) = s;
  return r;
}

Eigen::Matrix3d rotation_about_vector(const Eigen::Vector3d& unit_axis, double angle_rad) {
  assert(std::abs(unit_axis.norm() - 1.0) < 1e-9);
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  const double v = 1.0 - c;  // eq. 13: V θ = 1 − cos θ
  const Eigen::Vector3d& p = unit_axis;
  Eigen::Matrix3d r;
  // Eq. 12, written as the active matrix (columns are the images of e_x, e_y, e_z).
  r << p.x() * p.x() * v + c, p.x() * p.y() * v - p.z() * s, p.x() * p.z() * v + p.y() * s,
      p.x() * p.y() * v + p.z() * s, p.y() * p.y() * v + c, p.y() * p.z() * v - p.x() * s,
      p.x() * p.z() * v - p.y() * s, p.y() * p.z() * v + p.x() * s, p.z() * p.z() * v + c;
  return r;
}

Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

bool is_rotation(const Eigen::Matrix3d& r, double tolerance) {
  if (!r.allFinite()) return false;
  const double orth = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return orth <= tolerance && r.determinant() > 0.0;
}

}  // namespace kinelab::math
