// The real cube data (../shared/data/dlt/cube: 8 corners of a 14.5 × 12.3 × 14.5 cm box,
// 4 photographs), with the published test's tolerances (dltx's test_dltx.py): per-view RMS
// residual under 3, 3.1, 6.5, 3 px and a mean 3D error of the 4-view reconstruction of the
// corners under 0.11 cm. And the same numbers from an independent numpy implementation.
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/math/dlt.hpp>

#include "support/test_support.hpp"
#include "synthetic_cameras.hpp"

namespace kinelab::test {
namespace {

/// Reads name + numeric columns, in file order.
Eigen::MatrixXd read_points(const std::filesystem::path& file, const std::vector<std::string>& cols,
                            std::vector<std::string>& names) {
  std::string text = read_file(file);
  io::CsvReadOptions options;
  options.text_columns = {0};  // the cube files start with `name`
  const io::CsvTable t = io::parse_csv(text, file.string(), options);
  EXPECT_EQ(t.names().front(), "name");
  Eigen::MatrixXd out(static_cast<Eigen::Index>(cols.size()), static_cast<Eigen::Index>(t.rows));
  names.clear();
  for (std::size_t r = 0; r < t.rows; ++r) {
    names.push_back(t.text_at(r, 0));
    for (std::size_t k = 0; k < cols.size(); ++k)
      out(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(r)) = t.at(r, *t.column(cols[k]));
  }
  return out;
}

TEST(DltCube, RealCubeMeetsThePublishedTolerances) {
  KINELAB_REQUIRE_SHARED_DATA(cube, "dlt/cube");
  std::vector<std::string> names, view_names;
  const Eigen::Matrix3Xd xyz_cm = read_points(cube / "control_points.csv", {"X", "Y", "Z"}, names);
  ASSERT_EQ(xyz_cm.cols(), 8);
  const double limits_px[4] = {3.0, 3.1, 6.5, 3.0};
  std::vector<CameraCalibration> cams;
  std::vector<Eigen::Matrix2Xd> uv;
  for (int v = 0; v < 4; ++v) {
    const auto file = cube / ("view" + std::to_string(v + 1) + "_image_points.csv");
    uv.push_back(read_points(file, {"u", "v"}, view_names));
    ASSERT_EQ(view_names, names);
    // Calibrated in metres as calibrate.dlt does (units: cm): the answer must not depend on it.
    const auto fit = dlt::calibrate_dlt(xyz_cm / 100.0, uv.back(), dlt_options(11, "view" + std::to_string(v + 1)));
    std::printf("view %d: RMS residual %.4f px (limit %.1f), condition number %.3f\n", v + 1,
                fit.camera.rms_residual_px, limits_px[v], fit.camera.condition_number);
    EXPECT_LT(fit.camera.rms_residual_px, limits_px[v]);
    cams.push_back(fit.camera);
  }
  std::vector<dlt::TriangulationCamera> tc;
  for (const auto& c : cams) tc.push_back(dlt::make_triangulation_camera(c));
  double sum_cm = 0.0;
  for (Eigen::Index i = 0; i < 8; ++i) {
    std::vector<double> p;
    for (const auto& u : uv) {
      p.push_back(u(0, i));
      p.push_back(u(1, i));
    }
    const auto r = dlt::triangulate_point(tc, p, {});
    ASSERT_EQ(r.cameras_used, 4);
    const double e_cm = 100.0 * (r.xyz - xyz_cm.col(i) / 100.0).norm();
    std::printf("  %s: error %.4f cm, residual %.3f px\n", names[static_cast<std::size_t>(i)].c_str(), e_cm,
                r.residual_px);
    sum_cm += e_cm;
  }
  std::printf("4-view reconstruction of the corners: mean error %.4f cm (limit 0.11)\n", sum_cm / 8.0);
  EXPECT_LT(sum_cm / 8.0, 0.11);
}

TEST(DltCube, EqualsAnIndependentNumpyImplementation) {
  KINELAB_REQUIRE_SHARED_DATA(cube, "dlt/cube");
  const std::filesystem::path script = source_dir() / "tests/dlt/dlt_reference.py";
  std::vector<std::string> args = {python(), script.string(), (cube / "control_points.csv").string()};
  for (int v = 1; v <= 4; ++v) args.push_back((cube / ("view" + std::to_string(v) + "_image_points.csv")).string());
  const CommandResult res = run(args);
  ASSERT_EQ(res.exit_code, 0) << res.err;
  std::map<int, std::vector<double>> ref_l;
  std::map<std::string, Eigen::Vector3d> ref_x;
  std::istringstream lines(res.out);
  for (std::string tag; lines >> tag;) {
    if (tag == "L") {
      int v;
      lines >> v;
      std::vector<double> l(12);
      for (double& c : l) lines >> c;
      ref_l[v] = l;
    } else {
      std::string name;
      Eigen::Vector3d x;
      lines >> name >> x.x() >> x.y() >> x.z();
      ref_x[name] = x;
    }
  }
  ASSERT_EQ(ref_l.size(), 4u);
  ASSERT_EQ(ref_x.size(), 8u);
  std::vector<std::string> names, view_names;
  const Eigen::Matrix3Xd xyz_cm = read_points(cube / "control_points.csv", {"X", "Y", "Z"}, names);
  std::vector<dlt::TriangulationCamera> tc;
  std::vector<Eigen::Matrix2Xd> uv;
  for (int v = 0; v < 4; ++v) {
    uv.push_back(read_points(cube / ("view" + std::to_string(v + 1) + "_image_points.csv"), {"u", "v"}, view_names));
    // Same unit as the script (cm) here.
    const auto fit = dlt::calibrate_dlt(xyz_cm, uv.back());
    dlt::Coefficients ref;
    for (int k = 0; k < 11; ++k) ref[k] = ref_l[v][static_cast<std::size_t>(k)];
    // Two implementations of the same algorithm in double precision (Eigen's Jacobi SVD vs
    // LAPACK's): equal to rounding times the condition number (~3): 1e-10 relative.
    double worst = 0.0;
    for (int k = 0; k < 11; ++k) worst = std::max(worst, std::abs(fit.camera.dlt[k] - ref[k]) / ref.norm());
    EXPECT_LT(worst, 1e-10) << "view " << v + 1;
    EXPECT_NEAR(fit.camera.rms_residual_px, ref_l[v][11], 1e-9);
    tc.push_back(dlt::make_triangulation_camera(fit.camera));
  }
  for (Eigen::Index i = 0; i < 8; ++i) {
    std::vector<double> p;
    for (const auto& u : uv) {
      p.push_back(u(0, i));
      p.push_back(u(1, i));
    }
    const Eigen::Vector3d x = dlt::triangulate_point(tc, p, {}).xyz;
    EXPECT_LT((x - ref_x[names[static_cast<std::size_t>(i)]]).norm(), 1e-9) << names[static_cast<std::size_t>(i)];
  }
}

}  // namespace
}  // namespace kinelab::test
