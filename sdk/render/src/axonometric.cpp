#include "kinelab/render/axonometric.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "kinelab/number_text.hpp"

namespace kinelab::render {

View View::from_degrees(double phi_deg, double theta_deg) {
  constexpr double rad_per_deg = std::numbers::pi / 180.0;
  return View{phi_deg * rad_per_deg, theta_deg * rad_per_deg};
}

View plane_view(Plane plane) {
  constexpr double quarter_turn_rad = std::numbers::pi / 2.0;
  switch (plane) {
    case Plane::sagittal:
      return View{0.0, 0.0};  // XY: seen from +Z, X right, Y up
    case Plane::frontal:
      return View{quarter_turn_rad, 0.0};  // YZ: seen from +X, −Z right, Y up
    case Plane::transverse:
      return View{0.0, quarter_turn_rad};  // XZ: seen from +Y, X right, −Z up
    case Plane::invalid:
      break;
  }
  throw std::invalid_argument("plane_view: not a plane (expected sagittal, frontal or transverse)");
}

std::optional<Plane> plane_from_name(std::string_view name) {
  if (name == "sagittal") return Plane::sagittal;
  if (name == "frontal") return Plane::frontal;
  if (name == "transverse") return Plane::transverse;
  return std::nullopt;
}

std::string_view plane_name(Plane plane) {
  switch (plane) {
    case Plane::sagittal:
      return "sagittal";
    case Plane::frontal:
      return "frontal";
    case Plane::transverse:
      return "transverse";
    case Plane::invalid:
      break;
  }
  return "invalid";
}

// Eq. 1.
Eigen::Matrix3d rotation_about_y(double phi_rad) {
  const double c = std::cos(phi_rad);
  const double s = std::sin(phi_rad);
  Eigen::Matrix3d r;
  r << c, 0.0, -s,
       0.0, 1.0, 0.0,
       s, 0.0, c;
  return r;
}

// Eq. 2.
Eigen::Matrix3d rotation_about_x(double theta_rad) {
  const double c = std::cos(theta_rad);
  const double s = std::sin(theta_rad);
  Eigen::Matrix3d r;
  r << 1.0, 0.0, 0.0,
       0.0, c, -s,
       0.0, s, c;
  return r;
}

// Eq. 3, term by term.
Eigen::Matrix3d axonometric_matrix(const View& view) {
  const double cp = std::cos(view.phi_rad);
  const double sp = std::sin(view.phi_rad);
  const double ct = std::cos(view.theta_rad);
  const double st = std::sin(view.theta_rad);
  Eigen::Matrix3d m;
  m << cp,       0.0, -sp,
       -st * sp, ct,  -st * cp,
       ct * sp,  st,  ct * cp;
  return m;
}

namespace {

const View& finite(const View& view) {
  if (!std::isfinite(view.phi_rad) || !std::isfinite(view.theta_rad))
    throw std::invalid_argument("Axonometric: phi_rad = " + number_text(view.phi_rad) +
                                " and theta_rad = " + number_text(view.theta_rad) +
                                " must both be finite");
  return view;
}

}  // namespace

Axonometric::Axonometric(const View& v) : view(finite(v)), matrix(axonometric_matrix(v)) {}

}  // namespace kinelab::render
