// calibration.yaml and dlt_coefs.csv: exact round trips, the DLTdv layout, and parse
// errors that name the file and line.
#include <cmath>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <kinelab/error.hpp>
#include <kinelab/io/calibration_file.hpp>

#include "support/test_support.hpp"
#include "synthetic_cameras.hpp"

namespace kinelab::test {
namespace {

using ::testing::HasSubstr;

CameraSet sample_set() {
  const auto cams = four_cameras();
  CameraSet set;
  set.cameras.push_back(cams[0].calibration("left"));
  CameraCalibration c = cams[1].calibration("right \"B\" #2", false);
  c.parameters = 16;
  c.lens << -0.2, 0.031, -1.0 / 3.0, 1e-300, -7.5e-4;
  c.image_width_px = 1920;
  c.image_height_px = 1080;
  c.rms_residual_px = 0.123456789012345678;
  c.condition_number = 12.5;
  c.points_used = 24;
  set.cameras.push_back(c);
  set.cameras.push_back(cams[2].calibration("top"));
  return set;
}

std::string yaml_error(const std::string& text) {
  try {
    io::parse_calibration_yaml(text, "calib.yaml");
  } catch (const DataError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

TEST(CalibrationYaml, RoundTripIsExact) {
  const CameraSet set = sample_set();
  std::ostringstream os;
  io::write_calibration_yaml(os, set);
  const CameraSet back = io::parse_calibration_yaml(os.str(), "mem.yaml");
  ASSERT_EQ(back.cameras.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& a = set.cameras[i];
    const auto& b = back.cameras[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.parameters, b.parameters);
    EXPECT_EQ(a.dlt, b.dlt);  // shortest round-trip formatting: bit for bit
    EXPECT_EQ(a.lens, b.lens);
    EXPECT_EQ(a.image_width_px, b.image_width_px);
    EXPECT_EQ(a.image_height_px, b.image_height_px);
    EXPECT_EQ(a.points_used, b.points_used);
    EXPECT_TRUE(a.rms_residual_px == b.rms_residual_px ||
                (std::isnan(a.rms_residual_px) && std::isnan(b.rms_residual_px)));
  }
}

TEST(CalibrationYaml, AcceptsHandWrittenYamlOfTheSameSubset) {
  const std::string text =
      "# written by hand\n"
      "kinelab_calibration: 1\n"
      "cameras:\n"
      "- name: 'it''s'   # single-quoted\n"
      "  parameters: 11\n"
      "  dlt: [1, 2, 3, 4, 5, 6, 7, 8, 0.1, 0.2, +0.3]\n"
      "  rms_residual_px: .nan\n"
      "-\n"
      "  name: plain\n"
      "  parameters: 16\n"
      "  dlt: [1,2,3,4,5,6,7,8,0.1,0.2,0.3]\n"
      "  lens: [-0.1, 0, 0, 0, 1e-3]\n";
  const CameraSet set = io::parse_calibration_yaml(text, "hand.yaml");
  ASSERT_EQ(set.cameras.size(), 2u);
  EXPECT_EQ(set.cameras[0].name, "it's");
  EXPECT_DOUBLE_EQ(set.cameras[0].dlt[10], 0.3);
  EXPECT_TRUE(std::isnan(set.cameras[0].rms_residual_px));
  EXPECT_EQ(set.cameras[1].name, "plain");
  EXPECT_DOUBLE_EQ(set.cameras[1].lens[4], 1e-3);
}

TEST(CalibrationYaml, ErrorsNameFileAndLine) {
  const std::string head = "kinelab_calibration: 1\nunits: m\ncameras:\n  - name: a\n    parameters: 11\n";
  EXPECT_THAT(yaml_error(head + "    dlt: [1, 2, 3]\n"),
              HasSubstr("calib.yaml:6: 'dlt' needs 11 numbers (L1..L11), got 3"));
  EXPECT_THAT(yaml_error(head + "    dlt: [1,2,3,4,5,6,7,8,9,10,11]\n    focal: 3\n"),
              HasSubstr("calib.yaml:7: unknown camera key 'focal'"));
  EXPECT_THAT(yaml_error(head + "    dlt: [1,2,3,4,5,6,7,8,9,x,11]\n"),
              HasSubstr("calib.yaml:6: 'dlt' must be a number, got 'x'"));
  EXPECT_THAT(yaml_error("kinelab_calibration: 2\ncameras:\n"),
              HasSubstr("calib.yaml:1: calibration format 2 is not supported"));
  EXPECT_THAT(yaml_error("cameras:\n  - name: a\n"), HasSubstr("calib.yaml:1: not a kinelab calibration"));
  EXPECT_THAT(yaml_error("kinelab_calibration: 1\nunits: cm\n"), HasSubstr("calib.yaml:2: units must be m"));
  EXPECT_THAT(yaml_error(head), HasSubstr("calib.yaml:4: camera 'a' has no 'dlt' coefficients"));
  EXPECT_THAT(yaml_error(head + "    dlt: [1,2,3,4,5,6,7,8,9,10,11]\n  - name: a\n    parameters: 11\n"
                                "    dlt: [1,2,3,4,5,6,7,8,9,10,11]\n"),
              HasSubstr("calib.yaml:7: camera 'a' appears twice"));
  EXPECT_THAT(yaml_error("kinelab_calibration: 1\ncameras:\n  - name: b\n    parameters: 16\n"
                         "    dlt: [1,2,3,4,5,6,7,8,9,10,11]\n"),
              HasSubstr("calib.yaml:3: camera 'b' has 16 parameters but no 'lens' terms"));
  EXPECT_THAT(yaml_error("kinelab_calibration: 1\n\tcameras:\n"), HasSubstr("calib.yaml:2: a tab in the indentation"));
  EXPECT_THAT(yaml_error("kinelab_calibration: 1\ncolour: red\n"), HasSubstr("calib.yaml:2: unknown key 'colour'"));
}

TEST(DltCoefsCsv, DltdvLayoutAndExactRoundTrip) {
  const CameraSet set = sample_set();
  std::ostringstream os;
  io::write_dlt_coefs_csv(os, set);
  // DLTdv's layout: 11 lines, one comma-separated column per camera, no header.
  const std::string text = os.str();
  std::istringstream lines(text);
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << line;
    EXPECT_EQ(std::stod(line.substr(0, line.find(','))), set.cameras[0].dlt[n]);
  }
  EXPECT_EQ(n, 11);
  TempDir dir;
  write_file(dir / "dlt_coefs.csv", text);
  const CameraSet back = io::read_dlt_coefs_csv(dir / "dlt_coefs.csv", {"l", "r", "t"});
  ASSERT_EQ(back.cameras.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(back.cameras[i].dlt, set.cameras[i].dlt);
  EXPECT_EQ(back.cameras[1].name, "r");
  EXPECT_EQ(back.cameras[1].parameters, 11);
  EXPECT_EQ(io::read_dlt_coefs_csv(dir / "dlt_coefs.csv").cameras[2].name, "cam3");
}

TEST(DltCoefsCsv, ErrorsNameFileAndLine) {
  TempDir dir;
  std::string eleven;
  for (int i = 0; i < 11; ++i) eleven += std::to_string(i + 1) + ".5," + std::to_string(-i) + "\n";
  auto message = [&](const std::string& text, const std::vector<std::string>& names) {
    write_file(dir / "c.csv", text);
    try {
      io::read_dlt_coefs_csv(dir / "c.csv", names);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message(eleven + "1,1\n", {}), HasSubstr("c.csv: 12 rows; a DLT coefficient file has 11"));
  EXPECT_THAT(message(eleven, {"a", "b", "c"}), HasSubstr("2 camera columns but 3 camera names were given"));
  EXPECT_THAT(message(eleven, {"a", "a"}), HasSubstr("camera name 'a' is given twice"));
  std::string holed = eleven;
  holed.replace(holed.find("4.5,-3"), 6, "4.5,");
  EXPECT_THAT(message(holed, {}), HasSubstr("c.csv:4: L4 of camera 2 is empty or not a number"));
}

}  // namespace
}  // namespace kinelab::test
