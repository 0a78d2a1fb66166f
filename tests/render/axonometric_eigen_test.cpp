// A second method for eq. 3: the same viewing frame composed from Eigen::AngleAxisd, without
// the printed matrices.
//
// The paper turns the frame O-XYZ by φ about Y, then by −θ about the turned frame's x axis.
// Turns about the turning frame's own axes compose to the right, so the viewing frame's axes
// in lab coordinates are the columns of F = R_Y(φ) · R_x(−θ), and a lab point's coordinates
// in it are Fᵀ p. Eq. 3 must therefore equal Fᵀ, and eqs 1 and 2 the transposes of their
// single turns.
//
// Tolerance 1e-12: Eigen builds each turn from a quaternion (half-angle cos/sin, products,
// normalisation), a few tens of ulps at most, ~1e-14; 1e-12 leaves room for that and still
// fails by O(0.1) for a sign error, a swapped order, or φ and θ exchanged.
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "kinelab/render/axonometric.hpp"

namespace kr = kinelab::render;

namespace {

constexpr double kAgree = 1e-12;

Eigen::Matrix3d viewing_frame(double phi_rad, double theta_rad) {
  return (Eigen::AngleAxisd(phi_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(-theta_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

TEST(AxonometricCrossCheck, Eq3EqualsAngleAxisCompositionOnRandomViews) {
  std::mt19937_64 rng(1987);
  std::uniform_real_distribution<double> phi(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> theta(-std::numbers::pi / 2, std::numbers::pi / 2);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    const kr::View v{phi(rng), theta(rng)};
    const Eigen::Matrix3d reference = viewing_frame(v.phi_rad, v.theta_rad).transpose();
    const kr::Axonometric p(v);
    ASSERT_LE((p.matrix - reference).cwiseAbs().maxCoeff(), kAgree)
        << "phi " << v.phi_rad << " theta " << v.theta_rad;
    // And on a point (|p| <= 3√3: the tolerance scales with it).
    const Eigen::Vector3d q(coord(rng), coord(rng), coord(rng));
    ASSERT_LE((p.rotate(q) - reference * q).cwiseAbs().maxCoeff(), 6 * kAgree);
  }
}

TEST(AxonometricCrossCheck, Eq1AndEq2AreTheTransposedSingleTurns) {
  for (const double a : {-2.5, -0.7, 0.0, 0.3, 1.2, 3.0}) {
    const Eigen::Matrix3d turn_y = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d turn_x_minus = Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitX()).toRotationMatrix();
    EXPECT_LE((kr::rotation_about_y(a) - turn_y.transpose()).cwiseAbs().maxCoeff(), kAgree) << a;
    EXPECT_LE((kr::rotation_about_x(a) - turn_x_minus.transpose()).cwiseAbs().maxCoeff(), kAgree) << a;
  }
}

// The viewer's direction is the viewing frame's z axis (third column of F): θ raises it
// towards +Y, φ swings it from +Z towards +X.
TEST(AxonometricCrossCheck, TowardsViewerIsTheFramesZAxis) {
  for (const auto& [phi_deg, theta_deg] : {std::pair{45.0, -45.0}, {0.0, -90.0}, {30.0, 60.0}, {-120.0, 10.0}}) {
    const kr::View v = kr::View::from_degrees(phi_deg, theta_deg);
    const Eigen::Vector3d z_axis = viewing_frame(v.phi_rad, v.theta_rad).col(2);
    EXPECT_LE((kr::Axonometric(v).towards_viewer() - z_axis).cwiseAbs().maxCoeff(), kAgree);
  }
}
