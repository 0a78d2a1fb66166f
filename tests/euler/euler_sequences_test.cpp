// Euler/Cardan sequences: closed forms, round trips, the paper's equations, gimbal lock.
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/math/euler.hpp>
#include <kinelab/math/rotation.hpp>

namespace km = kinelab::math;
using km::EulerSequence;

namespace {

constexpr double kPi = std::numbers::pi;

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// Random angles in the canonical range, at least `margin` from the middle angle's singular values.
Eigen::Vector3d random_canonical(EulerSequence s, std::mt19937_64& rng, double margin) {
  std::uniform_real_distribution<double> outer(-kPi, kPi);
  const bool proper = km::is_proper_euler(s);
  std::uniform_real_distribution<double> middle(proper ? margin : -kPi / 2 + margin,
                                                proper ? kPi - margin : kPi / 2 - margin);
  return {outer(rng), middle(rng), outer(rng)};
}

// The paper's passive elementary matrices, written as in eqs 5–7.
Eigen::Matrix3d paper_phi(double p) {  // eq. 5, about x
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, std::cos(p), std::sin(p), 0, -std::sin(p), std::cos(p);
  return m;
}
Eigen::Matrix3d paper_psi(double p) {  // eq. 6, about Y
  Eigen::Matrix3d m;
  m << std::cos(p), 0, -std::sin(p), 0, 1, 0, std::sin(p), 0, std::cos(p);
  return m;
}
Eigen::Matrix3d paper_theta(double t) {  // eq. 7, about X
  return paper_phi(t);
}

}  // namespace

TEST(EulerSequence, NamesParseAndAxes) {
  EXPECT_EQ(km::all_euler_sequences().size(), 12u);
  for (EulerSequence s : km::all_euler_sequences()) {
    const std::string name(km::to_string(s));
    EXPECT_EQ(km::parse_euler_sequence(name), s);
    std::string lower = name;
    for (char& c : lower) c = static_cast<char>(std::tolower(c));
    EXPECT_EQ(km::parse_euler_sequence(lower), s);
    const auto axes = km::sequence_axes(s);
    EXPECT_NE(axes[0], axes[1]);
    EXPECT_NE(axes[1], axes[2]);
    EXPECT_EQ(km::is_proper_euler(s), axes[0] == axes[2]);
  }
  EXPECT_FALSE(km::parse_euler_sequence("XXY"));
  EXPECT_FALSE(km::parse_euler_sequence("paper"));
  EXPECT_THROW(km::sequence_axes(EulerSequence::invalid), kinelab::Error);
}

TEST(Rotation, ElementaryAndAboutVectorAgreeWithEigenAngleAxis) {
  // Eq. 12 against Eigen's independent AngleAxis implementation, and the elementary rotations.
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> ang(-4.0, 4.0);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double t = ang(rng);
    worst = std::max(worst, max_abs(km::rotation_about_vector(p, t) - Eigen::AngleAxisd(t, p).toRotationMatrix()));
    for (km::Axis a : {km::Axis::x, km::Axis::y, km::Axis::z})
      worst = std::max(worst, max_abs(km::rotation_about(a, t) - km::rotation_about_vector(km::unit_vector(a), t)));
  }
  EXPECT_LT(worst, 1e-15 * 8);  // a few ulps of entries of size <= 1
  // Counter-clockwise: +90 deg about Z takes X to Y.
  EXPECT_LT((km::rotation_about(km::Axis::z, kPi / 2) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(),
            1e-15);
  // The paper's passive matrices (eqs 5–7) are the transposes.
  EXPECT_LT(max_abs(paper_theta(0.7) - km::rotation_about(km::Axis::x, 0.7).transpose()), 1e-16);
  EXPECT_LT(max_abs(paper_psi(0.7) - km::rotation_about(km::Axis::y, 0.7).transpose()), 1e-16);
  // hat / vee
  const Eigen::Vector3d v(0.3, -1.2, 2.5), u(-0.7, 0.1, 0.4);
  EXPECT_LT((km::hat(v) * u - v.cross(u)).norm(), 1e-15);
  EXPECT_LT((km::vee(km::hat(v)) - v).norm(), 1e-16);
}

TEST(EulerSequence, KnownRotationsGiveBackTheirAnglesInEverySequence) {
  // Closed-form requirement: angles -> matrix -> angles reproduces the angles to 1e-12 rad,
  // for random angles at least 0.01 rad from the gimbal lock (there the first and third
  // angles carry an error of ~1e-16 / sin(0.01) ≈ 1e-14).
  std::mt19937_64 rng(42);
  for (EulerSequence s : km::all_euler_sequences()) {
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d q = random_canonical(s, rng, 0.01);
      const Eigen::Matrix3d r = km::euler_to_matrix(s, q);
      ASSERT_TRUE(km::is_rotation(r, 1e-14));
      const km::EulerAngles e = km::matrix_to_euler(s, r);
      ASSERT_FALSE(e.gimbal_lock);
      worst = std::max(worst, (e.angles_rad - q).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-12) << km::to_string(s);
    std::printf("round trip %s: max |angle error| %.3g rad over 2000 rotations\n",
                std::string(km::to_string(s)).c_str(), worst);
  }
}

TEST(EulerSequence, ExplicitProductOfElementaryRotations) {
  // Intrinsic: R = R_I(a) R_J(b) R_K(c), written out for two sequences.
  const Eigen::Vector3d q(0.3, -0.5, 1.1);
  const Eigen::Matrix3d xyz = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()).toRotationMatrix() *
                              Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()).toRotationMatrix() *
                              Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT(max_abs(km::euler_to_matrix(EulerSequence::XYZ, q) - xyz), 1e-15);
  const Eigen::Matrix3d zxz = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                              Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitX()).toRotationMatrix() *
                              Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT(max_abs(km::euler_to_matrix(EulerSequence::ZXZ, q) - zxz), 1e-15);
}

TEST(EulerSequence, EveryRotationIsReproducedByItsAngles) {
  // matrix -> angles -> matrix for random rotations (any angles, also outside the canonical range).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any(-10.0, 10.0);
  for (EulerSequence s : km::all_euler_sequences()) {
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
      const Eigen::Matrix3d r = km::euler_to_matrix(s, Eigen::Vector3d(any(rng), any(rng), any(rng)));
      const km::EulerAngles e = km::matrix_to_euler(s, r);
      worst = std::max(worst, max_abs(km::euler_to_matrix(s, e.angles_rad) - r));
      // canonical range
      EXPECT_GT(e.angles_rad[0], -kPi);
      EXPECT_LE(e.angles_rad[0], kPi);
      EXPECT_GT(e.angles_rad[2], -kPi);
      EXPECT_LE(e.angles_rad[2], kPi);
      if (km::is_proper_euler(s)) {
        EXPECT_GE(e.angles_rad[1], 0.0);
        EXPECT_LE(e.angles_rad[1], kPi);
      } else {
        EXPECT_GE(e.angles_rad[1], -kPi / 2);
        EXPECT_LE(e.angles_rad[1], kPi / 2);
      }
    }
    EXPECT_LT(worst, 1e-14) << km::to_string(s);
  }
}

TEST(EulerSequence, PaperDefinitionEqs4To8And15To17) {
  // Eq. 4: x = [Φ][Ψ][Θ] X, so [Φ][Ψ][Θ] is Rᵀ of the intrinsic XYX sequence (Θ, Ψ, Φ).
  const double theta = 0.4, psi = 1.1, phi = -0.6;
  const Eigen::Matrix3d passive = paper_phi(phi) * paper_psi(psi) * paper_theta(theta);
  const Eigen::Matrix3d r = km::euler_to_matrix(EulerSequence::XYX, Eigen::Vector3d(theta, psi, phi));
  EXPECT_LT(max_abs(passive - r.transpose()), 1e-15);
  // Eq. 8: the inverse is the transpose.
  EXPECT_LT(max_abs(paper_theta(theta).transpose() * paper_psi(psi).transpose() * paper_phi(phi).transpose() - r),
            1e-15);
  // Eqs 15–17 literally (tan⁻¹ and cos⁻¹, valid here: Θ, Φ in (−π/2, π/2), Ψ in (0, π)),
  // from the unit axes e_x = (x1, x2, x3), e_y = (y1, y2, y3) (eq. 11: the columns of R).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> half(-1.5, 1.5), mid(0.05, kPi - 0.05);
  double worst = 0.0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d q(half(rng), mid(rng), half(rng));
    const Eigen::Matrix3d m = km::euler_to_matrix(EulerSequence::XYX, q);
    const Eigen::Vector3d x = m.col(0), y = m.col(1);
    const double phi15 = std::atan(y[0] / (x[1] * y[2] - x[2] * y[1]));  // eq. 15
    const double psi16 = std::acos(x[0]);                               // eq. 16
    const double theta17 = std::atan(-x[1] / x[2]);                     // eq. 17
    const Eigen::Vector3d paper(theta17, psi16, phi15);
    const Eigen::Vector3d ours = km::matrix_to_euler(EulerSequence::XYX, m).angles_rad;
    // acos loses precision near 0 and π (error ~ ε / sin Ψ): 1e-12 covers Ψ ≥ 0.05.
    worst = std::max(worst, (paper - ours).cwiseAbs().maxCoeff());
    EXPECT_LT((ours - q).cwiseAbs().maxCoeff(), 1e-13);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(EulerSequence, GimbalLockIsFlaggedAndStillReproducesTheRotation) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> outer(-3.0, 3.0);
  for (EulerSequence s : km::all_euler_sequences()) {
    const bool proper = km::is_proper_euler(s);
    for (double b : proper ? std::vector<double>{0.0, kPi} : std::vector<double>{-kPi / 2, kPi / 2}) {
      for (int i = 0; i < 50; ++i) {
        const Eigen::Vector3d q(outer(rng), b, outer(rng));
        const Eigen::Matrix3d r = km::euler_to_matrix(s, q);
        const km::EulerAngles e = km::matrix_to_euler(s, r);
        EXPECT_TRUE(e.gimbal_lock) << km::to_string(s) << " b=" << b;
        EXPECT_EQ(e.angles_rad[2], 0.0);
        EXPECT_LT(e.singularity_distance_rad, 1e-15 * 4);
        EXPECT_LT(max_abs(km::euler_to_matrix(s, e.angles_rad) - r), 1e-14) << km::to_string(s);
      }
    }
    // Just outside the default threshold (1e-9 rad): not locked, and still exact to ~1e-16/2e-9.
    const double b_near = proper ? 3e-9 : kPi / 2 - 3e-9;
    const Eigen::Vector3d q(0.4, b_near, -0.9);
    const km::EulerAngles e = km::matrix_to_euler(s, km::euler_to_matrix(s, q));
    EXPECT_FALSE(e.gimbal_lock) << km::to_string(s);
    EXPECT_LT((e.angles_rad - q).cwiseAbs().maxCoeff(), 1e-6) << km::to_string(s);
    // A wider threshold (as for measured data) flags it.
    const km::EulerAngles wide = km::matrix_to_euler(s, km::euler_to_matrix(s, Eigen::Vector3d(0.4, proper ? 0.004 : kPi / 2 - 0.004, -0.9)), 0.005);
    EXPECT_TRUE(wide.gimbal_lock) << km::to_string(s);
    EXPECT_NEAR(wide.singularity_distance_rad, 0.004, 1e-12);
  }
}

TEST(EulerSequence, EquivalentAndCanonicalSolutions) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> any(-12.0, 12.0);
  for (EulerSequence s : km::all_euler_sequences()) {
    double worst_matrix = 0.0, worst_angles = 0.0;
    for (int i = 0; i < 500; ++i) {
      const Eigen::Vector3d q(any(rng), any(rng), any(rng));
      const Eigen::Matrix3d r = km::euler_to_matrix(s, q);
      worst_matrix = std::max(worst_matrix, max_abs(km::euler_to_matrix(s, km::equivalent_euler(s, q)) - r));
      const Eigen::Vector3d c = km::canonical_euler(s, q);
      worst_matrix = std::max(worst_matrix, max_abs(km::euler_to_matrix(s, c) - r));
      const km::EulerAngles e = km::matrix_to_euler(s, r);
      if (e.singularity_distance_rad > 0.01) worst_angles = std::max(worst_angles, (c - e.angles_rad).cwiseAbs().maxCoeff());
    }
    // Angle arithmetic on |q| ≤ 12 rad: rounding ~ 12 · 2⁻⁵² per operation.
    EXPECT_LT(worst_matrix, 1e-13) << km::to_string(s);
    EXPECT_LT(worst_angles, 1e-12) << km::to_string(s);
  }
  EXPECT_DOUBLE_EQ(km::wrap_to_pi(-kPi), kPi);
  EXPECT_NEAR(km::wrap_to_pi(3 * kPi + 0.25), -kPi + 0.25, 1e-15);
}
