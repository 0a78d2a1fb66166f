// input.points2d on hand-written files: landmarks from the header, frame gaps, missing
// cells, the bottom-left flip, and the refusals.
#include <cmath>

#include <gtest/gtest.h>

#include "io_fixture.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::test::io_data;
using kinelab::testing::TestContext;

std::shared_ptr<const kinelab::Points2D> read(const std::map<std::string, kinelab::Value>& params, TestContext& ctx) {
  const auto plugin = kinelab::test::stock_plugin("input_points2d");
  const auto out = plugin.run(params, {}, ctx);
  const auto points = out.all<kinelab::Points2D>("points");
  if (points.size() != 1) throw std::runtime_error("expected one Points2D");
  return points.front();
}

TEST(InputPoints2d, ReadsLandmarksFramesAndMissingCells) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto p = read({{"file", io_data("points2d_top_left.csv").string()}, {"camera", "left"}, {"fps", 100}}, ctx);
  EXPECT_EQ(p->camera, "left");
  EXPECT_EQ(p->landmarks, (std::vector<std::string>{"head", "right_knee"}));
  EXPECT_EQ(p->fps, 100.0);
  EXPECT_EQ(p->first_frame, 10);
  EXPECT_EQ(p->t0_s, 0.1);
  ASSERT_EQ(p->frames(), 4);  // frames 10..13; 12 is not in the file
  EXPECT_EQ(p->u(0, 0), 100.5);
  EXPECT_EQ(p->v(0, 0), 200.25);
  EXPECT_EQ(p->u(0, 1), 300.0);
  EXPECT_FALSE(p->has(1, 0));  // empty cells
  EXPECT_EQ(p->u(1, 1), 301.0);
  EXPECT_FALSE(p->has(2, 0));  // frame 12 skipped
  EXPECT_FALSE(p->has(2, 1));
  EXPECT_FALSE(p->has(3, 0));  // x given, y NaN: not digitized, both NaN
  EXPECT_TRUE(std::isnan(p->u(3, 0)));
  EXPECT_EQ(p->v(3, 1), 402.5);
  EXPECT_EQ(p->image_height_px, 0);
  bool warned = false;
  for (const auto& line : kinelab::test::log_text(ctx))
    warned = warned || line.find("warn: " + io_data("points2d_top_left.csv").string() +
                                 ":4: 1 point(s) have only one of x, y") == 0;
  EXPECT_TRUE(warned);
}

// Without skipped frames the reader writes every cell itself (no filling pass first): the
// missing ones must still come out NaN in both coordinates, and the log counts the rest.
TEST(InputPoints2d, EveryFramePresentStillMarksMissingCells) {
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "dense.csv",
                            "frame,a_x,a_y,b_x,b_y\n"
                            "0,1,2,,\n"
                            "1,NaN,4,5,6\n"
                            "2,7,8,9,10\n");
  TestContext ctx(dir.path(), 2);
  const auto p = read({{"file", (dir / "dense.csv").string()}, {"camera", "c"}, {"fps", 50}}, ctx);
  ASSERT_EQ(p->frames(), 3);
  EXPECT_TRUE(p->has(0, 0));
  EXPECT_TRUE(std::isnan(p->u(0, 1)) && std::isnan(p->v(0, 1)));  // empty cells
  EXPECT_TRUE(std::isnan(p->u(1, 0)) && std::isnan(p->v(1, 0)));  // only y: not digitized
  EXPECT_EQ(p->u(1, 1), 5.0);
  EXPECT_EQ(p->v(2, 1), 10.0);
  bool counted = false;
  for (const auto& line : kinelab::test::log_text(ctx))
    counted = counted || line.find("camera 'c': 2 landmarks, 3 frames from 0, 4 digitized points") != std::string::npos;
  EXPECT_TRUE(counted);
}

// A long file is copied by two threads in row ranges: the warning still names the first
// half-missing point in the file and counts them all.
TEST(InputPoints2d, LongFilesReportTheFirstHalfMissingPoint) {
  kinelab::test::TempDir dir;
  std::string text = "frame,a_x,a_y\n";
  for (int f = 0; f < 20000; ++f)
    text += std::to_string(f) + (f == 15000 || f == 19000 ? ",1," : ",1,2") + "\n";  // only x in two rows
  kinelab::test::write_file(dir / "long.csv", text);
  TestContext ctx(dir.path(), 2);
  const auto p = read({{"file", (dir / "long.csv").string()}, {"camera", "c"}, {"fps", 50}}, ctx);
  EXPECT_FALSE(p->has(15000, 0));
  EXPECT_TRUE(p->has(14999, 0));
  bool warned = false;
  for (const auto& line : kinelab::test::log_text(ctx))
    warned = warned || line.find("warn: " + (dir / "long.csv").string() + ":15002: 2 point(s) have only one of x, y") == 0;
  EXPECT_TRUE(warned);
}

TEST(InputPoints2d, BottomLeftOriginFlipsAboutTheMiddleRow) {
  // Height 480: rows 0..479. The bottom row (v_file 0) is row 479 from the top, the top
  // row (v_file 479) is row 0, and the middle 239.5 stays in place: v = 479 - v_file.
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto p = read({{"file", io_data("points2d_bottom_left.csv").string()},
                       {"camera", "side"},
                       {"fps", 50},
                       {"origin", "bottom-left"},
                       {"image_height", 480}},
                      ctx);
  ASSERT_EQ(p->frames(), 3);
  EXPECT_EQ(p->v(0, 0), 479.0);
  EXPECT_EQ(p->v(1, 0), 0.0);
  EXPECT_EQ(p->v(2, 0), 239.5);
  EXPECT_EQ(p->u(0, 0), 12.0);  // u unchanged
  EXPECT_EQ(p->u(2, 0), 14.0);
  EXPECT_EQ(p->image_height_px, 480);
}

std::string data_error(const std::string& text) {
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "c.csv", text);
  TestContext ctx(dir.path(), 2);
  try {
    read({{"file", (dir / "c.csv").string()}, {"camera", "c"}, {"fps", 60}}, ctx);
  } catch (const kinelab::DataError& e) {
    std::string m = e.what();
    const std::string prefix = (dir / "c.csv").string();
    if (m.rfind(prefix, 0) == 0) m = "c.csv" + m.substr(prefix.size());
    return m;
  }
  return "";
}

TEST(InputPoints2d, RefusesMalformedFiles) {
  EXPECT_EQ(data_error("time,a_x,a_y\n0,1,2\n"),
            "c.csv:1: the first column must be 'frame' (header frame,<landmark>_x,<landmark>_y,...), found 'time'");
  EXPECT_EQ(data_error("frame,a_x\n0,1\n"),
            "c.csv:1: expected frame followed by <landmark>_x,<landmark>_y pairs, found 2 columns");
  EXPECT_EQ(data_error("frame,a_x,b_y\n0,1,2\n"), "c.csv:1: column 3 'b_y' should be 'a_y' (it follows 'a_x')");
  EXPECT_EQ(data_error("frame,a_y,a_x\n0,1,2\n"),
            "c.csv:1: column 2 'a_y' should be '<landmark>_x' (pairs of <landmark>_x,<landmark>_y follow 'frame')");
  EXPECT_EQ(data_error("frame,a_x,a_y,a_x,a_y\n0,1,2,3,4\n"), "c.csv:1: landmark 'a' appears twice in the header");
  EXPECT_EQ(data_error("frame,a_x,a_y\n5,1,2\n4,1,2\n"),
            "c.csv:3: frame 4 follows frame 5; frame numbers must increase from row to row");
  EXPECT_EQ(data_error("frame,a_x,a_y\n5,1,2\n,1,2\n"), "c.csv:3: the frame column 'frame' is empty");
  EXPECT_EQ(data_error("frame,a_x,a_y\n0,1,2\n1,1\n"), "c.csv:3: 2 cells, but the header has 3 columns");
  EXPECT_EQ(data_error("frame,a_x,a_y\n0,1,x2\n"), "c.csv:2: column 'a_y': 'x2' is not a number");
  EXPECT_EQ(data_error("frame,a_x,a_y\n0,1,2\n100000000,1,2\n"),
            "c.csv:3: frame numbers jump from 0 to 100000000; 100000001 frames for 2 rows is too many (check that "
            "frame number)");
  EXPECT_EQ(data_error("frame,a_x,a_y\n"), "c.csv: no data rows after the header");
}

TEST(InputPoints2d, RefusesBadParameters) {
  const auto plugin = kinelab::test::stock_plugin("input_points2d");
  try {
    plugin.create({{"file", "x.csv"}, {"camera", "c"}, {"fps", 60}, {"origin", "bottom-left"}});
    FAIL() << "bottom-left without image_height accepted";
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(e.param(), "origin");
    EXPECT_STREQ(e.what(),
                 "origin: bottom-left needs image_height (the image height in pixels) to flip v; add image_height: "
                 "<pixels>");
  }
  try {
    plugin.create({{"file", "x.csv"}, {"camera", "c"}, {"fps", 60}, {"image_height", 480.5}});
    FAIL() << "fractional image_height accepted";
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(e.param(), "image_height");
  }
  EXPECT_THROW(plugin.create({{"file", "x.csv"}, {"camera", ""}, {"fps", 60}}), kinelab::ParamError);
  // create() must not read the file (it is called at validate time).
  EXPECT_NO_THROW(plugin.create({{"file", "/nonexistent/x.csv"}, {"camera", "c"}, {"fps", 60}}));
}

}  // namespace
