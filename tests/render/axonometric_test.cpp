// The paper's axonometric projection (Yamada et al. 1987, eqs 1-3) on cases worked by hand.
//
// Tolerances. cos and sin of a double angle are within 1 ulp of the true value (glibc), and
// π/4, π/2 are themselves rounded, so cos(π/2) is 6.1e-17, not 0. An entry of eq. 3 is at
// most a product of two such values, |entry| <= 1: its error is below 3 ulps of 1, 6.7e-16.
// kEntry = 1e-15 covers that and nothing more: a wrong sign or a swapped term is off by
// 0.5 or more.
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "kinelab/render/axonometric.hpp"

namespace kr = kinelab::render;

namespace {

constexpr double kEntry = 1e-15;
constexpr double kEps = std::numeric_limits<double>::epsilon();
const double r = std::sqrt(0.5);  // cos 45° = sin 45° = √2/2

const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
const Eigen::Vector3d ey = Eigen::Vector3d::UnitY();
const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();

void expect_near(const Eigen::Vector3d& got, const Eigen::Vector3d& want, double tol) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tol) << "component " << i << " of " << got.transpose();
}

}  // namespace

// Fig. 8 (left): φ = 45°, θ = −45°. cos φ = sin φ = r, cos θ = r, sin θ = −r. Eq. 3:
//   row 1:  cos φ, 0, −sin φ                      =  r,    0,   −r
//   row 2: −sin θ sin φ, cos θ, −sin θ cos φ       =  1/2,  r,   1/2
//   row 3:  cos θ sin φ, sin θ,  cos θ cos φ       =  1/2, −r,   1/2
// so the unit axes (the columns) go to
//   X -> ( r, 1/2,  1/2): right and up on the screen, towards the viewer
//   Y -> ( 0,   r,   −r): straight up, shortened to r, away from the viewer
//   Z -> (−r, 1/2,  1/2): left and up, towards the viewer
TEST(Axonometric, PaperFig8Phi45ThetaMinus45OnUnitAxes) {
  const kr::Axonometric p(kr::View::from_degrees(45.0, -45.0));
  expect_near(p.rotate(ex), {r, 0.5, 0.5}, kEntry);
  expect_near(p.rotate(ey), {0.0, r, -r}, kEntry);
  expect_near(p.rotate(ez), {-r, 0.5, 0.5}, kEntry);
  // The screen part and depth are the same numbers.
  EXPECT_NEAR(p.screen(ex).x(), r, kEntry);
  EXPECT_NEAR(p.screen(ex).y(), 0.5, kEntry);
  EXPECT_NEAR(p.depth(ey), -r, kEntry);
}

// Fig. 8 (right): φ = 0°, θ = −90°. cos φ = 1, sin φ = 0, cos θ = 0, sin θ = −1. Eq. 3:
//   row 1: 1, 0, 0;  row 2: −(−1)(0) = 0, 0, −(−1)(1) = 1;  row 3: 0, −1, 0
// so X -> (1, 0, 0) (right), Y -> (0, 0, −1) (a point: straight along the depth, away from
// the viewer), Z -> (0, 1, 0) (up): a plan of the XZ plane with Z up the screen.
TEST(Axonometric, PaperFig8Phi0ThetaMinus90OnUnitAxes) {
  const kr::Axonometric p(kr::View::from_degrees(0.0, -90.0));
  expect_near(p.rotate(ex), {1.0, 0.0, 0.0}, kEntry);
  expect_near(p.rotate(ey), {0.0, 0.0, -1.0}, kEntry);
  expect_near(p.rotate(ez), {0.0, 1.0, 0.0}, kEntry);
  // Y projects onto the screen origin: the vertical collapses to a point.
  EXPECT_NEAR(p.screen(ey).norm(), 0.0, kEntry);
}

// φ = θ = 0: cos 0 = 1 and sin 0 = 0 exactly, so eq. 3 is exactly the identity and
// (X2, Y2) = (X, Y) with no rounding at all (tolerance 0).
TEST(Axonometric, ZeroAnglesAreTheIdentityOnXY) {
  const kr::Axonometric p(kr::View{0.0, 0.0});
  EXPECT_EQ(p.matrix, Eigen::Matrix3d::Identity());
  const Eigen::Vector3d q(1.25, -3.5, 7.0);
  EXPECT_EQ(p.screen(q), Eigen::Vector2d(1.25, -3.5));
  EXPECT_EQ(p.depth(q), 7.0);
}

// Eqs 1 and 2 one by one at a quarter turn, by hand:
//   eq. 1, φ = 90°: X1 = −Z, Y1 = Y, Z1 = X;   eq. 2, θ = 90°: X2 = X1, Y2 = −Z1, Z2 = Y1.
TEST(Axonometric, Eq1AndEq2AtAQuarterTurn) {
  const Eigen::Vector3d q(1.0, 2.0, 3.0);
  expect_near(kr::rotation_about_y(std::numbers::pi / 2) * q, {-3.0, 2.0, 1.0}, 4 * kEntry);
  expect_near(kr::rotation_about_x(std::numbers::pi / 2) * q, {1.0, -3.0, 2.0}, 4 * kEntry);
}

// Eq. 3 is the product eq. 2 · eq. 1 (the order matters: eq. 1 · eq. 2 differs). Both sides
// are the same few products of cos and sin, so they agree to 2 ulps of 1.
TEST(Axonometric, Eq3IsEq2TimesEq1) {
  for (const double phi_deg : {-170.0, -45.0, 0.0, 30.0, 45.0, 120.0})
    for (const double theta_deg : {-90.0, -45.0, 0.0, 20.0, 60.0}) {
      const kr::View v = kr::View::from_degrees(phi_deg, theta_deg);
      const Eigen::Matrix3d product = kr::rotation_about_x(v.theta_rad) * kr::rotation_about_y(v.phi_rad);
      EXPECT_LE((kr::axonometric_matrix(v) - product).cwiseAbs().maxCoeff(), 2 * kEps)
          << "phi " << phi_deg << " theta " << theta_deg;
    }
  // The other order is a different matrix (so the check above can tell).
  const kr::View v = kr::View::from_degrees(45.0, -45.0);
  const Eigen::Matrix3d wrong = kr::rotation_about_y(v.phi_rad) * kr::rotation_about_x(v.theta_rad);
  EXPECT_GT((kr::axonometric_matrix(v) - wrong).cwiseAbs().maxCoeff(), 0.1);
}

// Eq. 3 is a rotation: MᵀM = I and det M = +1. Each entry of M has a relative error below
// 2 ulps (cos/sin 1 ulp, one product ½ ulp); an entry of MᵀM sums three products of them,
// Σ|M_ki||M_kj| <= 1 (Cauchy–Schwarz on unit columns), so its error is below
// (2+2+1)ε + 2ε (the two additions) = 7ε = 1.6e-15. A wrong sign breaks it by O(1).
TEST(Axonometric, MatrixIsOrthonormalWithDeterminantOne) {
  for (double phi_deg = -180.0; phi_deg <= 180.0; phi_deg += 15.0)
    for (double theta_deg = -90.0; theta_deg <= 90.0; theta_deg += 15.0) {
      const Eigen::Matrix3d m = kr::axonometric_matrix(kr::View::from_degrees(phi_deg, theta_deg));
      const double off = (m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      EXPECT_LE(off, 7 * kEps) << "phi " << phi_deg << " theta " << theta_deg;
      // det: six triple products, each within 3 ulps of at most 1 in size: 18ε + 5 additions.
      EXPECT_NEAR(m.determinant(), 1.0, 24 * kEps) << "phi " << phi_deg << " theta " << theta_deg;
    }
}

// A cube under φ = 30°, θ = 60° (cos φ = √3/2, sin φ = 1/2, cos θ = 1/2, sin θ = √3/2).
// Eq. 3, with s = √3:
//   X2 =  (s/2) X            − (1/2) Z
//   Y2 = −(s/4) X + (1/2) Y  − (3/4) Z
//   Z2 =  (1/4) X + (s/2) Y  + (s/4) Z
// The corners (±1, ±1, ±1) of the cube of side 2 centred at the origin, worked out:
TEST(Axonometric, CubeCornersUnderAKnownView) {
  const double s = std::sqrt(3.0);
  struct Corner {
    Eigen::Vector3d xyz;
    Eigen::Vector3d want;
  };
  const Corner corners[] = {
      {{+1, +1, +1}, {s / 2 - 0.5, -s / 4 + 0.5 - 0.75, 0.25 + s / 2 + s / 4}},
      {{+1, +1, -1}, {s / 2 + 0.5, -s / 4 + 0.5 + 0.75, 0.25 + s / 2 - s / 4}},
      {{+1, -1, +1}, {s / 2 - 0.5, -s / 4 - 0.5 - 0.75, 0.25 - s / 2 + s / 4}},
      {{+1, -1, -1}, {s / 2 + 0.5, -s / 4 - 0.5 + 0.75, 0.25 - s / 2 - s / 4}},
      {{-1, +1, +1}, {-s / 2 - 0.5, s / 4 + 0.5 - 0.75, -0.25 + s / 2 + s / 4}},
      {{-1, +1, -1}, {-s / 2 + 0.5, s / 4 + 0.5 + 0.75, -0.25 + s / 2 - s / 4}},
      {{-1, -1, +1}, {-s / 2 - 0.5, s / 4 - 0.5 - 0.75, -0.25 - s / 2 + s / 4}},
      {{-1, -1, -1}, {-s / 2 + 0.5, s / 4 - 0.5 + 0.75, -0.25 - s / 2 - s / 4}},
  };
  const kr::Axonometric p(kr::View::from_degrees(30.0, 60.0));
  // Three entries of size <= 1 summed, each within 3 ulps: 1e-15 per entry, 3e-15 here.
  for (const Corner& c : corners) expect_near(p.rotate(c.xyz), c.want, 3 * kEntry);
  // The nearest corner is the one towards the viewer, d = (1/4, s/2, s/4): (+1, +1, +1),
  // at depth |d|₁ = 1/4 + 3s/4; the farthest is its opposite.
  EXPECT_NEAR(p.depth({1, 1, 1}), 0.25 + 0.75 * s, 3 * kEntry);
  for (const Corner& c : corners) {
    EXPECT_LE(p.depth(c.xyz), p.depth({1, 1, 1}) + 3 * kEntry);
    EXPECT_GE(p.depth(c.xyz), p.depth({-1, -1, -1}) - 3 * kEntry);
  }
  // A rotation keeps the edges' length 2.
  EXPECT_NEAR((p.rotate({1, 1, 1}) - p.rotate({1, 1, -1})).norm(), 2.0, 8 * kEntry);
}

// The named planes (paper Fig. 3: sagittal XY, frontal YZ, transverse XZ) show their two
// axes on the screen and the third along the depth, towards the viewer.
TEST(Axonometric, NamedPlanesShowTheirAxes) {
  const kr::Axonometric sagittal(kr::plane_view(kr::Plane::sagittal));
  expect_near(sagittal.rotate(ex), {1, 0, 0}, kEntry);  // X right
  expect_near(sagittal.rotate(ey), {0, 1, 0}, kEntry);  // Y up
  expect_near(sagittal.rotate(ez), {0, 0, 1}, kEntry);  // seen from +Z

  const kr::Axonometric frontal(kr::plane_view(kr::Plane::frontal));
  expect_near(frontal.rotate(ez), {-1, 0, 0}, kEntry);  // −Z right (the runner's right on the left)
  expect_near(frontal.rotate(ey), {0, 1, 0}, kEntry);   // Y up
  expect_near(frontal.rotate(ex), {0, 0, 1}, kEntry);   // seen from +X, in front

  const kr::Axonometric transverse(kr::plane_view(kr::Plane::transverse));
  expect_near(transverse.rotate(ex), {1, 0, 0}, kEntry);   // X right
  expect_near(transverse.rotate(ez), {0, -1, 0}, kEntry);  // −Z up (the runner's right down)
  expect_near(transverse.rotate(ey), {0, 0, 1}, kEntry);   // seen from +Y, above

  expect_near(transverse.towards_viewer(), ey, kEntry);
  expect_near(frontal.towards_viewer(), ex, kEntry);
}

TEST(Axonometric, PlaneNamesRoundTripAndRefuseOthers) {
  for (const kr::Plane plane : {kr::Plane::sagittal, kr::Plane::frontal, kr::Plane::transverse})
    EXPECT_EQ(kr::plane_from_name(kr::plane_name(plane)), plane);
  EXPECT_EQ(kr::plane_from_name("Sagittal"), std::nullopt);
  EXPECT_EQ(kr::plane_from_name("coronal"), std::nullopt);
  EXPECT_EQ(kr::plane_from_name(""), std::nullopt);
  EXPECT_EQ(kr::plane_name(kr::Plane::invalid), "invalid");
  EXPECT_THROW(kr::plane_view(kr::Plane::invalid), std::invalid_argument);
}

TEST(Axonometric, RefusesNonFiniteAngles) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(kr::Axonometric(kr::View{nan, 0.0}), std::invalid_argument);
  EXPECT_THROW(kr::Axonometric(kr::View{0.0, inf}), std::invalid_argument);
}

TEST(Axonometric, DegreesConvertToRadians) {
  const kr::View v = kr::View::from_degrees(180.0, -90.0);
  EXPECT_DOUBLE_EQ(v.phi_rad, std::numbers::pi);
  EXPECT_DOUBLE_EQ(v.theta_rad, -std::numbers::pi / 2);
}
