// calibrate.dlt, input.calibration and reconstruct.dlt through `kinelab run` with the
// configs in tests/dlt/configs/ on synthetic cameras (files written here) and the real cube.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <kinelab/io/calibration_file.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/math/dlt.hpp>

#include "support/test_support.hpp"
#include "synthetic_cameras.hpp"

namespace kinelab::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

const std::vector<std::string> kCameras = {"left", "right", "top"};
const std::vector<std::string> kLandmarks = {"head", "hip", "knee", "toe"};
constexpr int kFrames = 60;

/// Synthetic capture: 3 cameras, 27 control points (mm), 4 landmarks over 60 frames.
struct Capture {
  std::vector<SyntheticCamera> cams;
  Eigen::Matrix3Xd control_m;
  Eigen::Matrix3Xd track_m;  // column f * landmarks + l
  explicit Capture(bool lens = false) {
    const auto four = four_cameras();
    cams = {four[0], four[1], four[2]};
    if (lens) {
      cams[0].lens << -0.18, 0.05, 0.0, 4e-4, -2e-4;
      cams[1].lens << 0.09, -0.03, 0.004, 0.0, 6e-4;
      cams[2].lens << -0.12, 0.02, -0.003, -5e-4, 3e-4;
    }
    // A 3 x 3 x 3 frame of 2 m with jitter, so no three points are exactly aligned.
    control_m.resize(3, 27);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    for (int i = 0; i < 27; ++i)
      control_m.col(i) = Eigen::Vector3d(i % 3 - 1.0, (i / 3) % 3, i / 9 - 1.0) +
                         Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
    track_m.resize(3, kFrames * 4);
    for (int f = 0; f < kFrames; ++f)
      for (int l = 0; l < 4; ++l) {
        const double t = f / 100.0;
        track_m.col(f * 4 + l) = Eigen::Vector3d(-0.8 + 1.5 * t + 0.1 * l, 1.7 - 0.4 * l + 0.1 * std::sin(9 * t + l),
                                                 0.2 * std::cos(5 * t) - 0.1 * l);
      }
  }

  /// The control-point file's text (mm); with `no_z_for_p3`, p3's Z cell is empty.
  std::string control_points_csv(bool no_z_for_p3 = false) const {
    std::string cp = "name,X,Y,Z\n";
    for (Eigen::Index i = 0; i < control_m.cols(); ++i)
      cp += "p" + std::to_string(i) + "," + num(1000 * control_m(0, i)) + "," + num(1000 * control_m(1, i)) + "," +
            (no_z_for_p3 && i == 3 ? std::string() : num(1000 * control_m(2, i))) + "\n";
    return cp;
  }

  /// Writes the calibration inputs; camera `lacking` omits control point p3 (and lists p4 empty).
  void write_calibration_files(const fs::path& dir, const std::string& lacking, bool lens) const {
    write_file(dir / "control_points_mm.csv", control_points_csv());
    for (std::size_t c = 0; c < cams.size(); ++c) {
      std::string s = "name,u,v\n";
      for (Eigen::Index i = 0; i < control_m.cols(); ++i) {
        if (kCameras[c] == lacking && i == 3) continue;
        const Eigen::Vector2d p = cams[c].observe(control_m.col(i), lens);
        s += "p" + std::to_string(i) + "," +
             (kCameras[c] == lacking && i == 4 ? std::string(",") : num(p.x()) + "," + num(p.y())) + "\n";
      }
      write_file(dir / (kCameras[c] + "_cal.csv"), s);
    }
  }

  /// Writes each camera's tracks as input.points2d CSV (frame,<landmark>_x,<landmark>_y,...).
  void write_tracks(const fs::path& dir, bool lens) const {
    for (std::size_t c = 0; c < cams.size(); ++c) {
      std::string s = "frame";
      for (const auto& l : kLandmarks) s += "," + l + "_x," + l + "_y";
      s += "\n";
      for (int f = 0; f < kFrames; ++f) {
        s += std::to_string(f + 1);
        for (int l = 0; l < 4; ++l) {
          const Eigen::Vector2d p = cams[c].observe(track_m.col(f * 4 + l), lens);
          // The toe is not digitised in the left camera in frames 10-14.
          if (c == 0 && l == 3 && f >= 10 && f < 15)
            s += ",,";
          else
            s += "," + num(p.x()) + "," + num(p.y());
        }
        s += "\n";
      }
      write_file(dir / (kCameras[c] + ".csv"), s);
    }
  }
};

fs::path copy_config(const std::string& name, const fs::path& dir) {
  const fs::path to = dir / name;
  fs::copy_file(source_dir() / "tests/dlt/configs" / name, to, fs::copy_options::overwrite_existing);
  return to;
}

io::CsvReadOptions text_columns_0_1() {
  io::CsvReadOptions o;
  o.text_columns = {0, 1};  // point, camera
  return o;
}

/// dltdv_coefs.csv for reconstruct_readback.yaml: the cameras of calib/calibration.yaml as
/// DLTdv 1-7 would store them (bottom-left origin, 1-based: x = u + 1, y = 1080 − v).
void write_dltdv_coefficients(const fs::path& dir) {
  CameraSet dltdv = io::read_calibration_yaml(dir / "calib" / "calibration.yaml");
  for (auto& c : dltdv.cameras) c.dlt = dlt::convert_image_axes(c.dlt, 1.0, 1.0, -1.0, 1080.0);
  std::ostringstream os;
  io::write_dlt_coefs_csv(os, dltdv);
  write_file(dir / "dltdv_coefs.csv", os.str());
}

bool cli_ready() { return run_kinelab({"--help"}).exit_code == 0; }

#define REQUIRE_CLI() \
  if (!cli_ready()) GTEST_FAIL() << "the kinelab CLI does not run (" << KINELAB_CLI << ")"

TEST(DltPipeline, CalibrateThenReadBackBothFilesAndReconstruct) {
  REQUIRE_CLI();
  TempDir dir;
  const Capture cap;
  cap.write_calibration_files(dir.path(), "top", false);
  cap.write_tracks(dir.path(), false);
  const auto cal = run_kinelab(
      {"run", copy_config("calibrate_synthetic.yaml", dir.path()).string(), "--out", (dir / "calib").string()});
  ASSERT_EQ(cal.exit_code, 0) << cal.out << cal.err;

  // The written calibration reproduces the generating coefficients (exact data, mm → m).
  const CameraSet set = io::read_calibration_yaml(dir / "calib" / "calibration.yaml");
  ASSERT_EQ(set.cameras.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(set.cameras[c].name, kCameras[c]);
    EXPECT_LT(coefficient_relative_error(set.cameras[c].dlt, cap.cams[c].dlt), 1e-9) << kCameras[c];
    EXPECT_EQ(set.cameras[c].points_used, c == 2 ? 25 : 27);  // top lacks p3 and p4
  }
  const CameraSet csv = io::read_dlt_coefs_csv(dir / "calib" / "dlt_coefs.csv", kCameras);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(csv.cameras[c].dlt, set.cameras[c].dlt);
  // The report: a row per (point, camera that shows it) and one object-space row per point.
  const io::CsvTable report = io::read_csv(dir / "calib" / "calibration_residuals.csv", text_columns_0_1());
  EXPECT_EQ(report.names(), (std::vector<std::string>{"point", "camera", "residual_px", "error_mm", "loo_error_mm"}));
  EXPECT_EQ(report.rows, 27u * 3 - 2 + 27);
  for (std::size_t r = 0; r < report.rows; ++r) {
    EXPECT_FALSE(report.text_at(r, 0) == "p3" && report.text_at(r, 1) == "top");
    if (report.text_at(r, 1).empty()) {
      EXPECT_LT(report.at(r, 3), 1e-6);  // mm, exact data
      EXPECT_LT(report.at(r, 4), 1e-6);
    } else {
      EXPECT_LT(report.at(r, 2), 1e-6);
    }
  }

  write_dltdv_coefficients(dir.path());
  // All three read-back calibrations reconstruct the tracks exactly; yaml and csv identically.
  const auto rec = run_kinelab(
      {"run", copy_config("reconstruct_readback.yaml", dir.path()).string(), "--out", (dir / "rec").string()});
  ASSERT_EQ(rec.exit_code, 0) << rec.out << rec.err;
  const io::CsvTable a = io::read_csv(dir / "rec" / "yaml_points3d.csv");
  const io::CsvTable b = io::read_csv(dir / "rec" / "csv_points3d.csv");
  ASSERT_EQ(a.rows, static_cast<std::size_t>(kFrames));
  ASSERT_EQ(a.names()[2], "head_X");
  double worst = 0.0;
  for (int f = 0; f < kFrames; ++f)
    for (int l = 0; l < 4; ++l)
      for (int k = 0; k < 3; ++k) {
        const auto row = static_cast<std::size_t>(f), col = static_cast<std::size_t>(2 + 3 * l + k);
        EXPECT_EQ(a.at(row, col), b.at(row, col));
        worst = std::max(worst, std::abs(a.at(row, col) - cap.track_m(k, f * 4 + l)));
      }
  const io::CsvTable d = io::read_csv(dir / "rec" / "dltdv_points3d.csv");
  double worst_dltdv = 0.0;
  for (int f = 0; f < kFrames; ++f)
    for (int l = 0; l < 4; ++l)
      for (int k = 0; k < 3; ++k)
        worst_dltdv =
            std::max(worst_dltdv, std::abs(d.at(static_cast<std::size_t>(f), static_cast<std::size_t>(2 + 3 * l + k)) -
                                           cap.track_m(k, f * 4 + l)));
  std::printf("pipeline reconstruction: worst error %.2e m (DLTdv bottom-left coefficients: %.2e m)\n", worst,
              worst_dltdv);
  EXPECT_LT(worst_dltdv, 1e-9);  // the origin conversion is exact (affine per axis)
  EXPECT_LT(worst, 1e-9);        // exact data; a 2 m volume: 1e-9 relative
  // Cameras used: 2 for the toe where the left camera lacks it, 3 elsewhere.
  const io::CsvTable res = io::read_csv(dir / "rec" / "yaml_points3d_residuals.csv");
  const auto toe_cams = *res.column("toe_cameras");
  for (int f = 0; f < kFrames; ++f)
    EXPECT_EQ(res.at(static_cast<std::size_t>(f), toe_cams), f >= 10 && f < 15 ? 2.0 : 3.0) << "frame " << f;
}

TEST(DltPipeline, SixteenParametersRecoverLensDistortionThroughTheCli) {
  REQUIRE_CLI();
  TempDir dir;
  const Capture cap(true);
  cap.write_calibration_files(dir.path(), "", true);
  const auto cfg = copy_config("calibrate_synthetic.yaml", dir.path()).string();
  const auto r11 = run_kinelab({"run", cfg, "--out", (dir / "c11").string()});
  const auto r16 = run_kinelab({"run", cfg, "--out", (dir / "c16").string(), "--set", "calib.parameters=16"});
  ASSERT_EQ(r11.exit_code, 0) << r11.err;
  ASSERT_EQ(r16.exit_code, 0) << r16.err;
  const CameraSet s11 = io::read_calibration_yaml(dir / "c11" / "calibration.yaml");
  const CameraSet s16 = io::read_calibration_yaml(dir / "c16" / "calibration.yaml");
  for (std::size_t c = 0; c < 3; ++c) {
    std::printf("%s: RMS 11 parameters %.3f px, 16 parameters %.2e px\n", kCameras[c].c_str(),
                s11.cameras[c].rms_residual_px, s16.cameras[c].rms_residual_px);
    EXPECT_GT(s11.cameras[c].rms_residual_px, 0.05);
    EXPECT_EQ(s16.cameras[c].parameters, 16);
    EXPECT_LT(s16.cameras[c].rms_residual_px, 1e-6);
    EXPECT_LT((s16.cameras[c].lens - cap.cams[c].lens).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_THAT(r16.err + r16.out, HasSubstr("dlt_coefs.csv holds L1..L11 only"));
}

TEST(DltPipeline, RefusalsNameTheStageTheFileAndWhatToDo) {
  REQUIRE_CLI();
  TempDir dir;
  const Capture cap;
  cap.write_calibration_files(dir.path(), "", false);
  const auto cfg = copy_config("calibrate_synthetic.yaml", dir.path()).string();
  // A control point without Z (NaN input).
  write_file(dir / "control_points_mm.csv", cap.control_points_csv(true));
  auto r = run_kinelab({"run", cfg, "--out", (dir / "o1").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("stage 'calib' (calibrate.dlt) failed"));
  EXPECT_THAT(r.err, HasSubstr("control_points_mm.csv:5: control point 'p3' has empty Z"));
  write_file(dir / "control_points_mm.csv", cap.control_points_csv());
  // A view with 5 points.
  write_file(dir / "top_cal.csv", "name,u,v\np0,1,2\np1,3,4\np2,5,6\np3,7,8\np4,9,10\np5,,\n");
  r = run_kinelab({"run", cfg, "--out", (dir / "o2").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err,
              HasSubstr("top_cal.csv: camera 'top': only 5 usable control points ('p0', 'p1', 'p2', 'p3', 'p4')"));
  // Exactly 6 points calibrate, but leaving one out would leave 5: a warning, no LOO errors.
  std::string six = "name,u,v\n";
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector2d p = cap.cams[2].observe(cap.control_m.col(i));
    six += "p" + std::to_string(i) + "," + num(p.x()) + "," + num(p.y()) + "\n";
  }
  write_file(dir / "top_cal.csv", six);
  r = run_kinelab({"run", cfg, "--out", (dir / "o6").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out + r.err, HasSubstr("6 control point(s) have no leave-one-out error ('p0', 'p1', 'p2', 'p3', "
                                       "'p4', 'p5'), because a camera cannot be calibrated without them"));
  // An image point that is not a control point.
  write_file(dir / "top_cal.csv", "name,u,v\np0,1,2\nq9,3,4\n");
  r = run_kinelab({"run", cfg, "--out", (dir / "o3").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("top_cal.csv:3: 'q9' is not a control point"));
  // parameters must be 11 or 16: a config error (exit 2).
  r = run_kinelab({"validate", cfg, "--set", "calib.parameters=13"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("parameters must be 11 or 16"));
}

TEST(DltPipeline, ReconstructRefusesUnsynchronisedInputsAndUnknownWeights) {
  REQUIRE_CLI();
  TempDir dir;
  const Capture cap;
  cap.write_calibration_files(dir.path(), "", false);
  cap.write_tracks(dir.path(), false);
  ASSERT_EQ(run_kinelab({"run", copy_config("calibrate_synthetic.yaml", dir.path()).string(), "--out",
                         (dir / "calib").string()})
                .exit_code,
            0);
  write_dltdv_coefficients(dir.path());
  const auto cfg = copy_config("reconstruct_readback.yaml", dir.path()).string();
  auto r = run_kinelab({"run", cfg, "--out", (dir / "o").string(), "--set", "right.fps=60"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err,
              HasSubstr("(reconstruct.dlt) failed: kinelab::DataError: the 2D points are not synchronised: camera 'left' has 100 fps"));
  EXPECT_THAT(r.err, HasSubstr("camera 'right' has 60 fps"));
  EXPECT_THAT(r.err, HasSubstr("put a sync.spline stage between the inputs and reconstruct.dlt"));
  // A camera the 2D inputs do not have is a config error, found before anything runs.
  r = run_kinelab({"run", cfg, "--out", (dir / "o2").string(), "--set", "recon_csv.weights={left: 1, side: 2}"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--set recon_csv.weights: error: parameter 'weights' of stage 'recon_csv' "
                               "(reconstruct.dlt): unknown camera 'side'; the inputs have cameras: left, right, top"));
}

TEST(DltPipeline, RealCubeThroughCalibrateDlt) {
  KINELAB_REQUIRE_SHARED_DATA(cube, "dlt/cube");
  REQUIRE_CLI();
  TempDir dir;
  const auto r = run_kinelab(
      {"run", (source_dir() / "tests/dlt/configs/calibrate_cube.yaml").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const CameraSet set = io::read_calibration_yaml(dir / "out" / "calibration.yaml");
  ASSERT_EQ(set.cameras.size(), 4u);
  const double limits[4] = {3.0, 3.1, 6.5, 3.0};
  for (std::size_t c = 0; c < 4; ++c) {
    std::printf("%s: RMS %.4f px\n", set.cameras[c].name.c_str(), set.cameras[c].rms_residual_px);
    EXPECT_LT(set.cameras[c].rms_residual_px, limits[c]);
  }
  const io::CsvTable report = io::read_csv(dir / "out" / "calibration_residuals.csv", text_columns_0_1());
  double sum = 0.0, sum_loo = 0.0;
  int n = 0;
  for (std::size_t row = 0; row < report.rows; ++row)
    if (report.text_at(row, 1).empty()) {
      sum += report.at(row, 3);
      sum_loo += report.at(row, 4);
      ++n;
    }
  ASSERT_EQ(n, 8);
  std::printf("cube via calibrate.dlt: mean object-space error %.3f mm, leave-one-out %.3f mm\n", sum / n, sum_loo / n);
  EXPECT_LT(sum / n, 1.1);  // the published 0.11 cm
  // Leaving a corner out of an 8-point calibration costs accuracy: its error grows.
  EXPECT_GT(sum_loo / n, sum / n);
}

}  // namespace
}  // namespace kinelab::test
