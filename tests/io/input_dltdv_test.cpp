// input.dltdv on DLTdv and Argus xypts files: column layout, names, origin conversions.
#include <cmath>

#include <gtest/gtest.h>

#include "io_fixture.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::test::io_data;
using kinelab::testing::TestContext;

std::vector<std::shared_ptr<const kinelab::Points2D>> read(std::map<std::string, kinelab::Value> params) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto plugin = kinelab::test::stock_plugin("input_dltdv");
  if (!params.count("file")) params["file"] = io_data("dltdv_xypts.csv").string();
  return plugin.run(params, {}, ctx).all<kinelab::Points2D>("points");
}

kinelab::Value list(std::vector<std::string> names) {
  kinelab::Value::List l;
  for (auto& n : names) l.emplace_back(std::move(n));
  return kinelab::Value(std::move(l));
}

TEST(InputDltdv, KeepsCoordinatesAndSplitsCameras) {
  const auto cams = read({{"fps", 200}, {"landmarks", list({"knee", "ankle"})}, {"cameras", list({"left", "right"})}});
  ASSERT_EQ(cams.size(), 2u);
  const auto& left = *cams[0];
  const auto& right = *cams[1];
  EXPECT_EQ(left.camera, "left");
  EXPECT_EQ(right.camera, "right");
  EXPECT_EQ(left.landmarks, (std::vector<std::string>{"knee", "ankle"}));
  EXPECT_EQ(left.first_frame, 1);  // DLTdv numbers frames from 1
  EXPECT_EQ(left.fps, 200.0);
  ASSERT_EQ(left.frames(), 3);
  // pt1 = knee, cam1 = left: columns 1-2; pt2 = ankle, cam2 = right: columns 7-8.
  EXPECT_EQ(left.u(0, 0), 100.0);
  EXPECT_EQ(left.v(0, 0), 200.0);
  EXPECT_EQ(right.u(0, 0), 110.0);
  EXPECT_EQ(right.v(1, 0), 211.0);
  EXPECT_EQ(left.u(2, 1), 302.0);
  EXPECT_FALSE(right.has(0, 1));  // NaN
  EXPECT_EQ(right.u(1, 1), 311.0);
  EXPECT_FALSE(left.has(2, 0));
}

TEST(InputDltdv, DefaultNamesComeFromTheFile) {
  const auto cams = read({{"fps", 100}});
  ASSERT_EQ(cams.size(), 2u);
  EXPECT_EQ(cams[0]->camera, "cam1");
  EXPECT_EQ(cams[1]->camera, "cam2");
  EXPECT_EQ(cams[0]->landmarks, (std::vector<std::string>{"pt1", "pt2"}));
}

TEST(InputDltdv, BottomLeftAndTopLeftConversions) {
  // DLTdv 1-7 (bottom-left, MATLAB 1-based): u = x - 1, v = H - y. The centre of the
  // bottom-left pixel, (1, 1), becomes (0, H - 1); the top-left pixel (1, H) becomes (0, 0).
  kinelab::Value::Map heights{{"left", kinelab::Value(480)}, {"right", kinelab::Value(1080)}};
  const auto flipped = read({{"fps", 100},
                             {"cameras", list({"left", "right"})},
                             {"origin", "bottom-left"},
                             {"image_height", kinelab::Value(heights)}});
  EXPECT_EQ(flipped[0]->u(0, 0), 99.0);
  EXPECT_EQ(flipped[0]->v(0, 0), 480.0 - 200.0);
  EXPECT_EQ(flipped[1]->v(0, 0), 1080.0 - 210.0);
  EXPECT_EQ(flipped[0]->image_height_px, 480);
  EXPECT_EQ(flipped[1]->image_height_px, 1080);
  EXPECT_FALSE(flipped[1]->has(0, 1));  // missing stays missing
  // DLTdv 8 (top-left, 1-based): u = x - 1, v = y - 1.
  const auto shifted = read({{"fps", 100}, {"origin", "top-left"}});
  EXPECT_EQ(shifted[0]->u(1, 1), 300.0);
  EXPECT_EQ(shifted[0]->v(1, 1), 400.0);
}

TEST(InputDltdv, ReadsArgusColumnNames) {
  const auto cams = read({{"file", io_data("argus_xypts.csv").string()}, {"fps", 30}});
  ASSERT_EQ(cams.size(), 2u);
  EXPECT_EQ(cams[0]->landmarks, (std::vector<std::string>{"wing_tip"}));
  EXPECT_EQ(cams[1]->u(1, 0), 5.5);
  EXPECT_FALSE(cams[0]->has(1, 0));
}

std::string data_error(const std::string& text, std::map<std::string, kinelab::Value> params = {{"fps", 100}}) {
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "xy.csv", text);
  params["file"] = (dir / "xy.csv").string();
  try {
    read(params);
  } catch (const kinelab::DataError& e) {
    std::string m = e.what();
    const std::string prefix = (dir / "xy.csv").string();
    if (m.rfind(prefix, 0) == 0) m = "xy.csv" + m.substr(prefix.size());
    return m;
  }
  return "";
}

TEST(InputDltdv, RefusesMalformedFilesAndNameCounts) {
  EXPECT_EQ(data_error("pt1_cam1_X,pt1_cam1_Z\n1,2\n"),
            "xy.csv:1: column 2 'pt1_cam1_Z' is not <point>_cam<k>_X or <point>_cam<k>_Y (a DLTdv/Argus xypts file "
            "has only those)");
  EXPECT_EQ(data_error("pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X\n1,2,3\n"),
            "xy.csv:1: no column for point 'pt1', camera 2, Y (every point needs X and Y for every camera)");
  EXPECT_EQ(data_error("pt1_cam1_X,pt1_cam1_Y,pt1_cam1_X\n1,2,3\n"),
            "xy.csv:1: column 3 'pt1_cam1_X' appears twice (also column 1)");
  EXPECT_EQ(data_error("pt1_cam1_X,pt1_cam1_Y\n1,2\n", {{"fps", 100}, {"landmarks", list({"a", "b"})}}),
            "xy.csv:1: the file has 1 points but `landmarks` names 2; give one name per point, in the file's order");
  EXPECT_EQ(data_error("pt1_cam1_X,pt1_cam1_Y\n1,2\n", {{"fps", 100}, {"cameras", list({"a", "b"})}}),
            "xy.csv:1: the file has 1 cameras but `cameras` names 2; give one name per camera (cam1, cam2, ...)");
  EXPECT_EQ(data_error("pt1_cam1_X,pt1_cam1_Y\n1,2,3\n"), "xy.csv:2: 3 cells, but the header has 2 columns");
  kinelab::Value::Map heights{{"cam1", kinelab::Value(480)}};
  EXPECT_EQ(data_error("pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,pt1_cam2_Y\n1,2,3,4\n",
                       {{"fps", 100}, {"origin", "bottom-left"}, {"image_height", kinelab::Value(heights)}}),
            "camera 'cam2' has no image_height; origin: bottom-left needs the image height of every camera");
}

TEST(InputDltdv, RefusesBadParameters) {
  const auto plugin = kinelab::test::stock_plugin("input_dltdv");
  try {
    plugin.create({{"file", "x.csv"}, {"fps", 100}, {"origin", "bottom-left"}});
    FAIL() << "bottom-left without image_height accepted";
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(e.param(), "origin");
  }
  try {
    plugin.create({{"file", "x.csv"}, {"fps", 100}, {"cameras", list({"a", "a"})}});
    FAIL() << "duplicate camera names accepted";
  } catch (const kinelab::ParamError& e) {
    EXPECT_STREQ(e.what(), "cameras names 'a' twice");
  }
  kinelab::Value::Map heights{{"a", kinelab::Value(480)}};
  try {
    plugin.create({{"file", "x.csv"},
                   {"fps", 100},
                   {"cameras", list({"a", "b"})},
                   {"origin", "bottom-left"},
                   {"image_height", kinelab::Value(heights)}});
    FAIL() << "missing height accepted";
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(e.param(), "image_height");
  }
}

}  // namespace
