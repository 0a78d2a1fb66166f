// The paper's segment frame (eqs 9–11) and the y/z-reference frame of the JCS.
#include <cmath>

#include <Eigen/Geometry>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <kinelab/math/rotation.hpp>
#include <kinelab/math/segment_frame.hpp>

namespace km = kinelab::math;

namespace {
Eigen::Vector3d random_point(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return {g(rng), g(rng), g(rng)};
}
}  // namespace

TEST(PaperSegmentFrame, WorkedExample) {
  // Thigh hip (0, 1, 0) -> knee (0, 0.5, 0); shank knee -> ankle (−0.3, 0.1, 0) (knee flexed).
  // y_i = hip − knee = +Y; y_{i−1} = knee − ankle = (0.3, 0.4, 0); dz = y_i × y_{i−1} ∝ −Z;
  // dx = y_i × dz ∝ −X... with the numbers: dz = (0, 0.5, 0) × (0.3, 0.4, 0) = (0, 0, −0.15).
  const Eigen::Vector3d hip(0, 1, 0), knee(0, 0.5, 0), ankle(-0.3, 0.1, 0);
  const auto r = km::paper_segment_frame(hip, knee, knee, ankle, 0.4, 0.0);
  ASSERT_EQ(r.status, km::FrameStatus::ok);
  EXPECT_LT((r.frame.axes.col(1) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((r.frame.axes.col(2) + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((r.frame.axes.col(0) + Eigen::Vector3d::UnitX()).norm(), 1e-15);  // x = y × z = Y × −Z = −X
  EXPECT_LT((r.frame.origin_m - Eigen::Vector3d(0, 0.8, 0)).norm(), 1e-15);   // 0.4 of the way from the hip
  EXPECT_NEAR(r.sin_angle, 0.6, 1e-15);  // sin of the angle between +Y and (0.3, 0.4, 0)/0.5
}

TEST(PaperSegmentFrame, RandomFramesAreRightHandedAndFollowEqs9To11) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p = random_point(rng), d = random_point(rng), ap = random_point(rng), ad = random_point(rng);
    const auto r = km::paper_segment_frame(p, d, ap, ad, 0.5, 1e-6);
    ASSERT_EQ(r.status, km::FrameStatus::ok);
    const Eigen::Matrix3d& m = r.frame.axes;
    EXPECT_TRUE(km::is_rotation(m, 1e-14));
    const Eigen::Vector3d y_i = p - d, y_prev = ap - ad;
    EXPECT_LT((m.col(1) - y_i.normalized()).norm(), 1e-14);                      // eq. 11, e_y
    EXPECT_LT((m.col(2) - y_i.cross(y_prev).normalized()).norm(), 1e-14);        // eq. 9
    EXPECT_LT((m.col(0) - y_i.cross(y_i.cross(y_prev)).normalized()).norm(), 1e-14);  // eq. 10
    EXPECT_LT((m.col(0) - m.col(1).cross(m.col(2))).norm(), 1e-14);              // x = y × z
    EXPECT_LT((r.frame.origin_m - 0.5 * (p + d)).norm(), 1e-14);
  }
}

TEST(PaperSegmentFrame, ParallelAndZeroLengthAreUndefined) {
  const Eigen::Vector3d a(0, 1, 0), b(0, 0.5, 0);
  EXPECT_EQ(km::paper_segment_frame(a, b, b, Eigen::Vector3d(0, 0.1, 0), 0.5, 0.0).status, km::FrameStatus::parallel);
  EXPECT_EQ(km::paper_segment_frame(a, b, Eigen::Vector3d(0, 0.1, 0), b, 0.5, 0.0).status,
            km::FrameStatus::parallel);  // anti-parallel
  EXPECT_EQ(km::paper_segment_frame(a, a, b, Eigen::Vector3d(1, 0, 0), 0.5, 0.0).status, km::FrameStatus::zero_length);
  // 1 degree apart: defined at a 0.5 degree threshold, undefined at 2 degrees.
  const double one = std::numbers::pi / 180;
  const Eigen::Vector3d tilted = b - 0.4 * Eigen::Vector3d(std::sin(one), std::cos(one), 0);
  EXPECT_EQ(km::paper_segment_frame(a, b, b, tilted, 0.5, 0.5 * one).status, km::FrameStatus::ok);
  EXPECT_EQ(km::paper_segment_frame(a, b, b, tilted, 0.5, 2 * one).status, km::FrameStatus::parallel);
  // Missing (NaN) landmarks never give a frame.
  EXPECT_NE(km::paper_segment_frame(a, Eigen::Vector3d::Constant(std::nan("")), b, tilted, 0.5, 0).status,
            km::FrameStatus::ok);
}

TEST(FrameFromYAndZReference, KeepsYExactAndZInTheReferencePlane) {
  std::mt19937_64 rng(8);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d y = random_point(rng), z_ref = random_point(rng), o = random_point(rng);
    const auto r = km::frame_from_y_and_z_reference(y, z_ref, o, 1e-6);
    ASSERT_EQ(r.status, km::FrameStatus::ok);
    const Eigen::Matrix3d& m = r.frame.axes;
    EXPECT_TRUE(km::is_rotation(m, 1e-14));
    EXPECT_LT((m.col(1) - y.normalized()).norm(), 1e-14);
    const Eigen::Vector3d z_perp = (z_ref - z_ref.dot(m.col(1)) * m.col(1)).normalized();
    EXPECT_LT((m.col(2) - z_perp).norm(), 1e-14);
    EXPECT_EQ(r.frame.origin_m, o);
  }
  EXPECT_EQ(km::frame_from_y_and_z_reference(Eigen::Vector3d::UnitY(), -2 * Eigen::Vector3d::UnitY(),
                                             Eigen::Vector3d::Zero(), 0.0)
                .status,
            km::FrameStatus::parallel);
}
