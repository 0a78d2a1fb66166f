// Every refusal of calibrate_dlt: the message says why and what to do.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <kinelab/error.hpp>
#include <kinelab/math/dlt.hpp>

#include "synthetic_cameras.hpp"

namespace kinelab::test {
namespace {

using ::testing::HasSubstr;

std::string refusal(const Eigen::Matrix3Xd& object, const Eigen::Matrix2Xd& image, const dlt::DltOptions& options) {
  try {
    dlt::calibrate_dlt(object, image, options);
  } catch (const DataError& e) {
    return e.what();
  }
  ADD_FAILURE() << "calibrate_dlt did not refuse";
  return {};
}

TEST(DltRefusal, FewerThanSixPoints) {
  const auto cam = four_cameras()[0];
  const Eigen::Matrix3Xd x = random_points(5, 1);
  const std::string m = refusal(x, project_all(cam, x), dlt_options(11, "left", {"p1", "p2", "p3", "p4", "p5"}));
  EXPECT_THAT(m, HasSubstr("camera 'left'"));
  EXPECT_THAT(m, HasSubstr("only 5 usable control points ('p1', 'p2', 'p3', 'p4', 'p5')"));
  EXPECT_THAT(m, HasSubstr("the 11-parameter DLT needs at least 6"));
  EXPECT_THAT(m, HasSubstr("digitise more control points in this view"));
}

TEST(DltRefusal, FewerThanEightPointsForSixteenParameters) {
  const auto cam = four_cameras()[0];
  const Eigen::Matrix3Xd x = random_points(7, 2);
  const std::string m = refusal(x, project_all(cam, x), dlt_options(16, "top"));
  EXPECT_THAT(m, HasSubstr("only 7 usable control points"));
  EXPECT_THAT(m, HasSubstr("the 16-parameter DLT needs at least 8"));
}

TEST(DltRefusal, CoplanarControlPoints) {
  const auto cam = four_cameras()[1];
  Eigen::Matrix3Xd x = random_points(20, 3);
  // All on the tilted plane X + 2Z = 0.5 (not an axis plane, so no coordinate is constant).
  for (Eigen::Index i = 0; i < x.cols(); ++i) x(0, i) = 0.5 - 2.0 * x(2, i);
  const std::string m = refusal(x, project_all(cam, x), dlt_options(11, "right"));
  EXPECT_THAT(m, HasSubstr("camera 'right': the 20 control points are coplanar"));
  EXPECT_THAT(m, HasSubstr("spread off the best-fit plane is"));
  EXPECT_THAT(m, HasSubstr("needs control points spread in depth: add points off that plane"));
  // Also for the 16-parameter model, which starts from the 11-parameter solution.
  EXPECT_THAT(refusal(x, project_all(cam, x), dlt_options(16)), HasSubstr("coplanar"));
}

TEST(DltRefusal, IllConditionedSystemReportsItsConditionNumber) {
  // A degenerate configuration that is not coplanar (Hartley & Zisserman, sec. 7.1.1): 6
  // points on a plane plus 2 on one line through the camera centre. The resection then has a
  // two-dimensional family of solutions, so σ₁₁ of the normalised system is ~0.
  const auto cam = four_cameras()[0];
  const Eigen::Vector3d centre = -cam.r.transpose() * cam.t;
  Eigen::Matrix3Xd x(3, 8);
  x << 0.0, 1.0, 0.0, 1.0, 0.5, 0.2, 0.0, 0.0,  //
      0.0, 0.0, 1.0, 1.0, 0.3, 0.8, 0.0, 0.0,   //
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  const Eigen::Vector3d q(0.4, 0.5, 1.2);
  x.col(6) = q;
  x.col(7) = q + 0.3 * (centre - q);
  const std::string m = refusal(x, project_all(cam, x), dlt_options(11, "left"));
  EXPECT_THAT(m, HasSubstr("camera 'left': the calibration system is ill-conditioned: condition number "));
  EXPECT_THAT(m, HasSubstr("(limit 1e+10)"));
  EXPECT_THAT(m, HasSubstr("use control points spread through the capture volume"));
  // The number in the message is the condition number, and it is huge.
  const auto at = m.find("condition number ") + std::string("condition number ").size();
  const double reported = std::strtod(m.c_str() + at, nullptr);
  std::printf("degenerate configuration: reported condition number %.3g\n", reported);
  EXPECT_GT(reported, 1e10);
}

TEST(DltRefusal, NonFiniteInput) {
  const auto cam = four_cameras()[2];
  Eigen::Matrix3Xd x = random_points(10, 4);
  Eigen::Matrix2Xd uv = project_all(cam, x);
  Eigen::Matrix3Xd bad_x = x;
  bad_x(2, 3) = std::numeric_limits<double>::quiet_NaN();
  std::string m = refusal(bad_x, uv, dlt_options(11, "c3", {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j"}));
  EXPECT_THAT(m, HasSubstr("camera 'c3': control point 'd' has a non-finite object coordinate (X, Y, Z = "));
  EXPECT_THAT(m, HasSubstr("nan)"));
  EXPECT_THAT(m, HasSubstr("give all three coordinates of every control point"));
  Eigen::Matrix2Xd bad_uv = uv;
  bad_uv(0, 7) = std::numeric_limits<double>::infinity();
  m = refusal(x, bad_uv, {});
  EXPECT_THAT(m, HasSubstr("control point #8 has a non-finite image coordinate"));
  EXPECT_THAT(m, HasSubstr("leave points this view does not show out of the calibration"));
}

TEST(DltRefusal, OriginInTheCamerasFocalPlane) {
  // Camera at (0, 1, 5) looking along +X: its focal plane is X = 0, which holds the origin.
  const SyntheticCamera cam = make_camera({0.0, 1.0, 5.0}, {10.0, 1.0, 5.0}, 1200.0);
  const Eigen::Matrix3Xd x = random_points(15, 5, {6.0, 1.0, 5.0}, {1.0, 1.0, 1.0});
  Eigen::Matrix2Xd uv(2, x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Eigen::Vector3d h = cam.p * x.col(i).homogeneous();
    uv.col(i) = h.head<2>() / h.z();
  }
  const std::string m = refusal(x, uv, dlt_options(11, "side"));
  EXPECT_THAT(m, HasSubstr("lies in the camera's focal plane"));
  EXPECT_THAT(m, HasSubstr("move the coordinate origin"));
}

}  // namespace
}  // namespace kinelab::test
