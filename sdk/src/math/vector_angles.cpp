// Angles between vectors: relative (eqs 28–30) and projected along a view (eqs 21–27).
#include "kinelab/math/vector_angles.hpp"

#include <cctype>
#include <cmath>

#include <Eigen/Geometry>
#include <string>

#include "kinelab/error.hpp"

namespace kinelab::math {

std::optional<double> relative_angle_rad(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (!a.allFinite() || !b.allFinite()) return std::nullopt;
  if (!(a.norm() >= kMinVectorNorm) || !(b.norm() >= kMinVectorNorm)) return std::nullopt;
  // Eqs 28–30: in the frame X = a, Z = a × b (eq. 28), Y = Z × a (eq. 29), b has
  // X2 = a·b / |a| and Y2 = |a × b| / |a| ≥ 0, so θ = tan⁻¹(Y2 / X2) ∈ [0, π].
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

std::optional<double> projected_angle_rad(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& view) {
  if (!a.allFinite() || !b.allFinite() || !view.allFinite()) return std::nullopt;
  const double na = a.norm(), nb = b.norm(), nv = view.norm();
  if (!(na >= kMinVectorNorm) || !(nb >= kMinVectorNorm) || !(nv >= kMinVectorNorm)) return std::nullopt;
  const Eigen::Vector3d dy = view.cross(a);  // eq. 21: Dy = r3 × r1
  const Eigen::Vector3d dx = dy.cross(view);  // eq. 22: Dx = Dy × r3
  // a parallel to view: no direction in the picture to measure from.
  if (!(dy.norm() >= kMinVectorNorm * na * nv)) return std::nullopt;
  // b parallel to view: it projects to a point.
  if (!(view.cross(b).norm() >= kMinVectorNorm * nb * nv)) return std::nullopt;
  // Eqs 23–26: the rows of R are the unit axes; (X2, Y2) are b's first two coordinates.
  const double x2 = dx.normalized().dot(b);
  const double y2 = dy.normalized().dot(b);
  return std::atan2(y2, x2);  // eq. 27, −π..π
}

std::optional<Plane> parse_plane(std::string_view text) {
  std::string upper(text);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (Plane p : {Plane::XY, Plane::YX, Plane::YZ, Plane::ZY, Plane::ZX, Plane::XZ})
    if (to_string(p) == upper) return p;
  return std::nullopt;
}

std::string_view to_string(Plane plane) {
  switch (plane) {
    case Plane::XY: return "XY";
    case Plane::YX: return "YX";
    case Plane::YZ: return "YZ";
    case Plane::ZY: return "ZY";
    case Plane::ZX: return "ZX";
    case Plane::XZ: return "XZ";
    case Plane::invalid: break;
  }
  return "invalid";
}

Eigen::Vector3d plane_normal(Plane plane) {
  if (plane == Plane::invalid) throw Error("plane_normal: invalid plane");
  const std::string_view name = to_string(plane);
  const Eigen::Vector3d first = unit_vector(*parse_axis(name.substr(0, 1)));
  const Eigen::Vector3d second = unit_vector(*parse_axis(name.substr(1, 1)));
  return first.cross(second);
}

bool plane_contains(Plane plane, Axis axis) {
  if (plane == Plane::invalid || axis == Axis::invalid) return false;
  return to_string(plane).find(to_string(axis)) != std::string_view::npos;
}

std::optional<double> plane_angle_rad(const Eigen::Vector3d& segment, Plane plane, const Eigen::Vector3d& reference) {
  return projected_angle_rad(reference, segment, plane_normal(plane));
}

}  // namespace kinelab::math
