// The angle plugins in real pipelines through the CLI: input.points3d -> metrics ->
// export.csv with the stock hurdler body model, checked against the motion the points were
// made from; config and data errors as the CLI reports them.
#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/points3d_csv.hpp>
#include <kinelab/math/euler.hpp>
#include <kinelab/math/rotation.hpp>

#include "metric_fixture.hpp"
#include "support/test_support.hpp"

namespace km = kinelab::math;
namespace kt = kinelab::test;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;
constexpr int kFrames = 120;
constexpr double kFps = 100.0;

// Known motion of the right thigh (paper sequence, Θ Ψ Φ) and knee angle (rad).
Eigen::Vector3d thigh_angles(double t) {
  return {0.3 + 0.4 * std::sin(2 * t), 1.0 + 0.3 * std::sin(3 * t), -0.2 + 0.5 * std::cos(2.5 * t)};
}
double knee_angle(double t) { return 2.2 + 0.6 * std::sin(4 * t); }  // 92..160 deg between the segments

// Writes all 15 hurdler landmarks: the right leg follows the known motion (thigh frame =
// euler_to_matrix(XYX, thigh_angles), shank in the thigh's x-y plane at knee_angle), the
// rest is a fixed, non-degenerate pose.
std::shared_ptr<kinelab::Points3D> hurdler_points() {
  auto p = kt::make_points({"head", "right_shoulder", "left_shoulder", "right_elbow", "left_elbow", "right_wrist",
                            "left_wrist", "right_hip", "left_hip", "right_knee", "left_knee", "right_ankle",
                            "left_ankle", "right_toe", "left_toe"},
                           kFrames, kFps);
  for (int f = 0; f < kFrames; ++f) {
    const double t = f / kFps;
    const Eigen::Vector3d hip(1.0 + 2.0 * t, 0.95, 0.1);
    const Eigen::Matrix3d r = km::euler_to_matrix(km::EulerSequence::XYX, thigh_angles(t));
    const Eigen::Vector3d knee = hip - 0.44 * r.col(1);
    // The shank's long axis knee - ankle makes the knee angle with knee->hip, turned about +z.
    const double k = knee_angle(t);
    const Eigen::Vector3d ankle = knee + 0.41 * (r * Eigen::Vector3d(std::sin(k), std::cos(k), 0.0));
    kt::set_point(*p, "right_hip", f, hip);
    kt::set_point(*p, "right_knee", f, knee);
    kt::set_point(*p, "right_ankle", f, ankle);
    kt::set_point(*p, "right_toe", f, ankle + Eigen::Vector3d(0.15, -0.05, 0.0));
    const Eigen::Vector3d o(1.0 + 2.0 * t, 0.0, 0.0);
    kt::set_point(*p, "left_hip", f, o + Eigen::Vector3d(0, 0.95, -0.1));
    kt::set_point(*p, "left_knee", f, o + Eigen::Vector3d(0.1, 0.5, -0.1));
    kt::set_point(*p, "left_ankle", f, o + Eigen::Vector3d(0.0, 0.1, -0.1));
    kt::set_point(*p, "left_toe", f, o + Eigen::Vector3d(0.15, 0.0, -0.1));
    kt::set_point(*p, "right_shoulder", f, o + Eigen::Vector3d(0, 1.45, 0.18));
    kt::set_point(*p, "left_shoulder", f, o + Eigen::Vector3d(0, 1.45, -0.18));
    kt::set_point(*p, "right_elbow", f, o + Eigen::Vector3d(0.05, 1.2, 0.2));
    kt::set_point(*p, "left_elbow", f, o + Eigen::Vector3d(-0.05, 1.2, -0.2));
    kt::set_point(*p, "right_wrist", f, o + Eigen::Vector3d(0.15, 1.0, 0.2));
    kt::set_point(*p, "left_wrist", f, o + Eigen::Vector3d(-0.15, 1.0, -0.2));
    kt::set_point(*p, "head", f, o + Eigen::Vector3d(0, 1.7, 0));
  }
  return p;
}

void write_points(const std::filesystem::path& file, const kinelab::Points3D& p) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  kinelab::io::write_points3d_csv(out, p);
}

std::string config(const std::string& stages) {
  return "kinelab: 1\nname: angles\nmodel: " + (kt::source_dir() / "configs/models/hurdler.yaml").string() +
         "\nstages:\n  - id: points\n    use: input.points3d\n    with: {file: points.csv}\n" + stages;
}

}  // namespace

TEST(EulerPipeline, MetricsThroughTheCliMatchTheKnownMotion) {
  kt::TempDir dir;
  write_points(dir / "points.csv", *hurdler_points());
  kt::write_file(dir / "angles.yaml",
                 config("  - id: knee\n    use: metric.relative_angle\n    inputs: [points]\n"
                        "    with: {a: [right_knee, right_hip], b: [right_knee, right_ankle], name: knee}\n"
                        "  - id: thigh\n    use: metric.euler\n    inputs: [points]\n"
                        "    with: {segment: right_thigh}\n"
                        "  - id: sag\n    use: metric.plane_angle\n    inputs: [points]\n"
                        "    with: {segment: right_thigh, plane: XY, axis: -Y, name: thigh_sag}\n"
                        "  - id: proj\n    use: metric.projected_angle\n    inputs: [points]\n"
                        "    with: {a: [right_knee, right_hip], b: [right_knee, right_ankle], view: Z, name: knee_z}\n"
                        "  - id: jk\n    use: metric.joint_angles\n    inputs: [points]\n"
                        "    with: {joint: knee, side: right}\n"
                        "  - id: export\n    use: export.csv\n    inputs: [points, knee, thigh, sag, proj, jk]\n"));
  const auto out = dir / "out";
  const auto r = kt::run_kinelab({"run", (dir / "angles.yaml").string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto table = kinelab::io::read_csv(out / "series.csv");
  auto col = [&](const std::string& name) {
    const auto c = table.column(name);
    if (!c) throw std::runtime_error("series.csv has no column " + name);
    return *c;
  };
  ASSERT_EQ(table.rows, static_cast<std::size_t>(kFrames));
  const auto points = hurdler_points();
  double worst_euler = 0.0, worst_knee = 0.0;
  for (std::size_t f = 0; f < table.rows; ++f) {
    const double t = static_cast<double>(f) / kFps;
    const Eigen::Vector3d q = thigh_angles(t) * kDeg;
    worst_euler = std::max({worst_euler, std::abs(table.at(f, col("right_thigh_theta")) - q[0]),
                            std::abs(table.at(f, col("right_thigh_psi")) - q[1]),
                            std::abs(table.at(f, col("right_thigh_phi")) - q[2])});
    worst_knee = std::max(worst_knee, std::abs(table.at(f, col("knee")) - knee_angle(t) * kDeg));
    EXPECT_EQ(table.at(f, col("right_thigh_flag")), 0.0);
    // Seen from lab +Z: the closed form atan2(Z·(a × b), a·b − a_z b_z) of the points.
    const auto fi = static_cast<Eigen::Index>(f);
    const Eigen::Vector3d a = points->at(fi, 7) - points->at(fi, 9), b = points->at(fi, 11) - points->at(fi, 9);
    EXPECT_NEAR(table.at(f, col("knee_z")), std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y()) * kDeg,
                1e-9);
    // Knee flexion (JCS, leg-plane femur) = 180 − the knee angle; adduction 0 by construction.
    EXPECT_NEAR(table.at(f, col("right_knee_flexion")), 180.0 - knee_angle(t) * kDeg, 1e-9);
    EXPECT_NEAR(table.at(f, col("right_knee_adduction")), 0.0, 1e-9);
    // The thigh's sagittal angle from the points (independent of the plugin).
    const Eigen::Vector3d s = points->at(static_cast<Eigen::Index>(f), 9) - points->at(static_cast<Eigen::Index>(f), 7);
    EXPECT_NEAR(table.at(f, col("thigh_sag")), std::atan2(s.x(), -s.y()) * kDeg, 1e-9);
  }
  // export.csv writes numbers that read back exactly; the angles themselves are exact to ~1e-13 deg.
  EXPECT_LT(worst_euler, 1e-9);
  EXPECT_LT(worst_knee, 1e-9);
  // Units in the sidecar.
  const std::string sidecar = kt::read_file(out / "series.json");
  EXPECT_NE(sidecar.find("deg/s"), std::string::npos);
}

TEST(EulerPipeline, BadParametersAreConfigErrors) {
  kt::TempDir dir;
  write_points(dir / "points.csv", *hurdler_points());
  kt::write_file(dir / "bad.yaml", config("  - id: thigh\n    use: metric.euler\n    inputs: [points]\n"
                                          "    with: {segment: right_femur}\n"));
  const auto r = kt::run_kinelab({"validate", (dir / "bad.yaml").string()});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("segment 'right_femur' is not in body model 'hurdler'"), std::string::npos)
      << r.out << r.err;
  kt::write_file(dir / "bad2.yaml", config("  - id: knee\n    use: metric.relative_angle\n    inputs: [points]\n"
                                           "    with: {a: [right_knee, right_heel], b: right_shank}\n"));
  const auto r2 = kt::run_kinelab({"validate", (dir / "bad2.yaml").string()});
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_NE((r2.out + r2.err).find("landmark 'right_heel' is not in body model"), std::string::npos) << r2.out << r2.err;
}

TEST(EulerPipeline, DataErrorsStopTheRunWithTheStageNamed) {
  kt::TempDir dir;
  auto p = hurdler_points();
  for (int f = 0; f < kFrames; ++f) kt::set_point(*p, "right_ankle", f, Eigen::Vector3d::Constant(std::nan("")));
  write_points(dir / "points.csv", *p);
  kt::write_file(dir / "run.yaml", config("  - id: thigh\n    use: metric.euler\n    inputs: [points]\n"
                                          "    with: {segment: right_thigh}\n"));
  const auto r = kt::run_kinelab({"run", (dir / "run.yaml").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("stage 'thigh' (metric.euler) failed"), std::string::npos) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("right_ankle"), std::string::npos) << r.out << r.err;
}

TEST(EulerPipeline, DescribeListsTheDeclaredParameters) {
  const auto r = kt::run_kinelab({"describe", "metric.euler"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* p : {"segment", "adjacent", "name", "sequence", "unwrap", "mass_centre", "singular_threshold_deg"})
    EXPECT_NE(r.out.find(p), std::string::npos) << p;
  for (const char* plugin : {"metric.relative_angle", "metric.projected_angle", "metric.plane_angle", "metric.joint_angles"})
    EXPECT_EQ(kt::run_kinelab({"describe", plugin}).exit_code, 0) << plugin;
}
