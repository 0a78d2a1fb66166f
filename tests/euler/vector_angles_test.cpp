// Relative angle (eqs 28–30), projected angle (eqs 21–27) and fixed-plane angles.
#include <cmath>

#include <Eigen/Geometry>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <kinelab/math/vector_angles.hpp>

namespace km = kinelab::math;

namespace {
constexpr double kPi = std::numbers::pi;
const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();

Eigen::Vector3d random_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return {g(rng), g(rng), g(rng)};
}
}  // namespace

TEST(RelativeAngle, ClosedForms) {
  EXPECT_DOUBLE_EQ(*km::relative_angle_rad(X, Y), kPi / 2);
  EXPECT_DOUBLE_EQ(*km::relative_angle_rad(X, 3.0 * X), 0.0);
  EXPECT_DOUBLE_EQ(*km::relative_angle_rad(X, -2.0 * X), kPi);
  EXPECT_NEAR(*km::relative_angle_rad(X, Eigen::Vector3d(1, 1, 0)), kPi / 4, 1e-15);
  // Symmetric and 0..π, never signed.
  EXPECT_NEAR(*km::relative_angle_rad(Eigen::Vector3d(1, -1, 0), X), kPi / 4, 1e-15);
  // The paper's knee (Fig. 11): thigh vector knee->hip up, shank knee->ankle down: straight = 180.
  const Eigen::Vector3d hip(0, 0.9, 0), knee(0.02, 0.5, 0), ankle(0.04, 0.1, 0);
  EXPECT_NEAR(*km::relative_angle_rad(hip - knee, ankle - knee), kPi, 1e-12);
}

TEST(RelativeAngle, RandomVectorsAgreeWithAcosAndAreAccurateNearZero) {
  std::mt19937_64 rng(9);
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d a = random_vector(rng), b = random_vector(rng);
    const double reference = std::acos(a.dot(b) / (a.norm() * b.norm()));
    if (reference < 0.01 || reference > kPi - 0.01) continue;  // acos is ill-conditioned there
    worst = std::max(worst, std::abs(*km::relative_angle_rad(a, b) - reference));
    EXPECT_NEAR(*km::relative_angle_rad(1e-3 * a, 5e2 * b), *km::relative_angle_rad(a, b), 1e-14);  // scale-free
  }
  EXPECT_LT(worst, 1e-13);  // acos(x) with |x| ≤ cos(0.01): error ≲ 1e-16 / sin(0.01)
  // Tiny angles: atan2 keeps full relative precision where acos returns 0.
  EXPECT_NEAR(*km::relative_angle_rad(X, Eigen::Vector3d(1, 1e-9, 0)), 1e-9, 1e-22);
  EXPECT_NEAR(*km::relative_angle_rad(X, Eigen::Vector3d(-1, 1e-9, 0)), kPi - 1e-9, 1e-15);
}

TEST(RelativeAngle, UndefinedForZeroOrNonFinite) {
  EXPECT_FALSE(km::relative_angle_rad(Eigen::Vector3d::Zero(), X));
  EXPECT_FALSE(km::relative_angle_rad(X, Eigen::Vector3d(0, std::nan(""), 0)));
}

TEST(ProjectedAngle, SignsRangeAndCounterClockwiseConvention) {
  // Seen from +Z (right-hand rule about +Z): X -> Y is +90, X -> -Y is −90.
  EXPECT_NEAR(*km::projected_angle_rad(X, Y, Z), kPi / 2, 1e-15);
  EXPECT_NEAR(*km::projected_angle_rad(X, -Y, Z), -kPi / 2, 1e-15);
  EXPECT_NEAR(*km::projected_angle_rad(X, Y, -Z), -kPi / 2, 1e-15);  // reversing the view flips the sign
  EXPECT_NEAR(*km::projected_angle_rad(Y, X, Z), -kPi / 2, 1e-15);   // swapping a, b flips the sign
  EXPECT_NEAR(std::abs(*km::projected_angle_rad(X, -X, Z)), kPi, 1e-15);
  EXPECT_NEAR(*km::projected_angle_rad(X, Eigen::Vector3d(-1, 1, 0), Z), 3 * kPi / 4, 1e-15);
  EXPECT_NEAR(*km::projected_angle_rad(X, Eigen::Vector3d(-1, -1, 0), Z), -3 * kPi / 4, 1e-15);
  // Components along the view do not matter (it is the angle in the picture).
  EXPECT_NEAR(*km::projected_angle_rad(Eigen::Vector3d(1, 0, 5), Eigen::Vector3d(1, 1, -7), Z), kPi / 4, 1e-15);
  // About +X: Y -> Z is +90 (Y × Z = X).
  EXPECT_NEAR(*km::projected_angle_rad(Y, Z, X), kPi / 2, 1e-15);
}

// The paper's sign (Yamada et al. 1987, eqs 21-27): the angle of r2 (b) against r1 (a) seen
// FROM r3 (view), counter-clockwise positive in that picture. The picture is built here
// independently of eqs 21-27: an eye at the tip of `view` looking back at the origin (looking
// direction d = -view) with an up vector u; picture right = d x u (a camera looking along -Z
// with up +Y has right +X). Counter-clockwise in the picture turns right towards up.
TEST(ProjectedAngle, SignIsCounterClockwiseSeenFromTheViewVector) {
  auto seen_from = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& view) {
    const Eigen::Vector3d d = -view.normalized();
    const Eigen::Vector3d helper = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d up = (helper - helper.dot(d) * d).normalized();
    const Eigen::Vector3d right = d.cross(up);
    const double ax = a.dot(right), ay = a.dot(up), bx = b.dot(right), by = b.dot(up);
    return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  };
  // Closed form: seen from +Z (the eye above the XY plane), X -> Y turns counter-clockwise.
  EXPECT_NEAR(seen_from(X, Y, Z), kPi / 2, 1e-15);
  EXPECT_NEAR(*km::projected_angle_rad(X, Y, Z), kPi / 2, 1e-15);
  std::mt19937 rng(87);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), v(u(rng), u(rng), u(rng));
    const double want = seen_from(a, b, v);
    if (std::abs(std::abs(want) - kPi) < 1e-6) continue;  // +-180 is one angle with two signs
    // Both are atan2 of O(1) terms from unit-scale vectors: agreement to 1e-12 rad.
    const auto got = km::projected_angle_rad(a, b, v);
    ASSERT_TRUE(got) << i;
    EXPECT_NEAR(*got, want, 1e-12) << i;
  }
}

TEST(ProjectedAngle, RandomVectorsAgreeWithTheClosedForm) {
  // Independent closed form: θ = atan2(v̂·(a × b), a·b − (a·v̂)(b·v̂)).
  std::mt19937_64 rng(13);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d a = random_vector(rng), b = random_vector(rng), v = random_vector(rng);
    const Eigen::Vector3d vh = v.normalized();
    const double reference = std::atan2(vh.dot(a.cross(b)), a.dot(b) - a.dot(vh) * b.dot(vh));
    const double ours = *km::projected_angle_rad(a, b, v);
    EXPECT_GE(ours, -kPi);
    EXPECT_LE(ours, kPi);
    double d = std::abs(ours - reference);
    d = std::min(d, 2 * kPi - d);
    worst = std::max(worst, d);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(ProjectedAngle, UndefinedAlongTheView) {
  EXPECT_FALSE(km::projected_angle_rad(Z, X, Z));        // a along the view
  EXPECT_FALSE(km::projected_angle_rad(X, -2.0 * Z, Z));  // b along the view
  EXPECT_FALSE(km::projected_angle_rad(X, Y, Eigen::Vector3d::Zero()));
  EXPECT_FALSE(km::projected_angle_rad(Eigen::Vector3d::Zero(), Y, Z));
}

TEST(PlaneAngle, PlanesNormalsAndSense) {
  EXPECT_EQ(km::plane_normal(km::Plane::XY), Z);
  EXPECT_EQ(km::plane_normal(km::Plane::YZ), X);
  EXPECT_EQ(km::plane_normal(km::Plane::ZX), Y);
  EXPECT_EQ(km::plane_normal(km::Plane::XZ), -Y);
  EXPECT_EQ(km::plane_normal(km::Plane::YX), -Z);
  EXPECT_EQ(km::plane_normal(km::Plane::ZY), -X);
  EXPECT_EQ(km::parse_plane("xz"), km::Plane::XZ);
  EXPECT_FALSE(km::parse_plane("XX"));
  EXPECT_TRUE(km::plane_contains(km::Plane::XZ, km::Axis::z));
  EXPECT_FALSE(km::plane_contains(km::Plane::XZ, km::Axis::y));
  // Positive from the first axis of the name towards the second.
  for (km::Plane p : {km::Plane::XY, km::Plane::YX, km::Plane::YZ, km::Plane::ZY, km::Plane::ZX, km::Plane::XZ}) {
    const std::string name(km::to_string(p));
    const Eigen::Vector3d first = km::unit_vector(*km::parse_axis(name.substr(0, 1)));
    const Eigen::Vector3d second = km::unit_vector(*km::parse_axis(name.substr(1, 1)));
    EXPECT_NEAR(*km::plane_angle_rad(second, p, first), kPi / 2, 1e-15) << name;
    EXPECT_NEAR(*km::plane_angle_rad(first + second, p, first), kPi / 4, 1e-15) << name;
    EXPECT_NEAR(*km::plane_angle_rad(first - second, p, first), -kPi / 4, 1e-15) << name;
  }
  // Thigh swinging forward (distal end ahead): angle against −Y in XY is positive.
  const Eigen::Vector3d thigh = Eigen::Vector3d(0.5, -0.8, 0.1).normalized();  // hip -> knee
  EXPECT_NEAR(*km::plane_angle_rad(thigh, km::Plane::XY, -Y), std::atan2(0.5, 0.8), 1e-15);
  // Perpendicular to the plane: undefined.
  EXPECT_FALSE(km::plane_angle_rad(Z, km::Plane::XY, X));
}
