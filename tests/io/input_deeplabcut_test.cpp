// input.deeplabcut on single- and multi-animal DeepLabCut CSVs: names, the likelihood
// threshold, and malformed headers.
#include <gtest/gtest.h>

#include "io_fixture.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::test::io_data;
using kinelab::testing::TestContext;

std::shared_ptr<const kinelab::Points2D> read(std::map<std::string, kinelab::Value> params) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto plugin = kinelab::test::stock_plugin("input_deeplabcut");
  if (!params.count("file")) params["file"] = io_data("deeplabcut_single.csv").string();
  params.emplace("camera", "front");
  params.emplace("fps", 120);
  const auto points = plugin.run(params, {}, ctx).all<kinelab::Points2D>("points");
  if (points.size() != 1) throw std::runtime_error("expected one Points2D");
  return points.front();
}

TEST(InputDeeplabcut, ReadsBodyPartsWithTheDefaultThreshold) {
  const auto p = read({});
  EXPECT_EQ(p->camera, "front");
  EXPECT_EQ(p->landmarks, (std::vector<std::string>{"knee", "ankle"}));
  EXPECT_EQ(p->first_frame, 0);
  ASSERT_EQ(p->frames(), 3);
  EXPECT_EQ(p->u(0, 0), 10.5);
  EXPECT_EQ(p->v(0, 0), 20.5);
  EXPECT_FALSE(p->has(0, 1));  // likelihood 0.3 < 0.6
  EXPECT_TRUE(p->has(1, 0));   // 0.6 is not under 0.6
  EXPECT_EQ(p->u(1, 1), 31.0);
  EXPECT_FALSE(p->has(2, 0));  // 0.59999 < 0.6
  EXPECT_FALSE(p->has(2, 1));  // empty cells
}

TEST(InputDeeplabcut, ThresholdIsAParameter) {
  const auto all = read({{"min_likelihood", 0.0}});
  EXPECT_TRUE(all->has(0, 1));
  EXPECT_TRUE(all->has(2, 0));
  const auto strict = read({{"min_likelihood", 0.99}});
  EXPECT_TRUE(strict->has(0, 0));
  EXPECT_FALSE(strict->has(1, 0));
  EXPECT_FALSE(strict->has(1, 1));
}

TEST(InputDeeplabcut, MultiAnimalNamesAndSelection) {
  const auto both = read({{"file", io_data("deeplabcut_multi.csv").string()}});
  EXPECT_EQ(both->landmarks, (std::vector<std::string>{"runner1_knee", "runner2_knee"}));
  EXPECT_EQ(both->first_frame, 5);
  EXPECT_EQ(both->u(0, 1), 3.0);
  EXPECT_FALSE(both->has(1, 1));  // likelihood 0.1
  const auto one = read({{"file", io_data("deeplabcut_multi.csv").string()}, {"individual", "runner2"}});
  EXPECT_EQ(one->landmarks, (std::vector<std::string>{"knee"}));
  EXPECT_EQ(one->v(0, 0), 4.0);
}

std::string data_error(const std::string& text, std::map<std::string, kinelab::Value> params = {}) {
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "d.csv", text);
  params["file"] = (dir / "d.csv").string();
  try {
    read(params);
  } catch (const kinelab::DataError& e) {
    std::string m = e.what();
    const std::string prefix = (dir / "d.csv").string();
    if (m.rfind(prefix, 0) == 0) m = "d.csv" + m.substr(prefix.size());
    return m;
  }
  return "";
}

TEST(InputDeeplabcut, RefusesMalformedFiles) {
  EXPECT_EQ(data_error("frame,a_x,a_y\n0,1,2\n"),
            "d.csv:1: a DeepLabCut CSV starts with a 'scorer' row (then bodyparts and coords), found 'frame'");
  EXPECT_EQ(data_error("scorer,s,s,s\nbodyparts,a,a,a\n0,1,2,3\n"),
            "d.csv:3: expected the header rows scorer, [individuals,] bodyparts, coords; no 'coords' row found");
  EXPECT_EQ(data_error("scorer,s,s,s\nbodyparts,a,a,a\ncoords,x,y,z\n0,1,2,3\n"),
            "d.csv:3: column 4 of the coords row is 'z', expected 'likelihood' (x, y, likelihood per body part)");
  EXPECT_EQ(data_error("scorer,s,s,s\nbodyparts,a,a,b\ncoords,x,y,likelihood\n0,1,2,3\n"),
            "d.csv: columns 2-4 do not belong to one body part ('a', 'a', 'b')");
  EXPECT_EQ(data_error("scorer,s,s\nbodyparts,a,a\ncoords,x,y\n0,1,2\n"),
            "d.csv:3: expected the index column then x, y, likelihood per body part; found 3 columns");
  EXPECT_EQ(data_error("scorer,s,s,s\nbodyparts,a,a,a\ncoords,x,y,likelihood\nimg001.png,1,2,3\n"),
            "d.csv:4: the first cell 'img001.png' is not a frame number; input.deeplabcut reads the CSV of an analysed "
            "video (labeled-data CollectedData files list images, not frames)");
  EXPECT_EQ(data_error("scorer,s,s,s\nbodyparts,a,a,a\ncoords,x,y,likelihood\n0,1,2,0.9\n", {{"individual", "x"}}),
            "d.csv: `individual` is set but the file has no 'individuals' header row (it is a single-animal file)");
  EXPECT_EQ(data_error("scorer,s,s,s\nindividuals,i1,i1,i1\nbodyparts,a,a,a\ncoords,x,y,likelihood\n0,1,2,0.9\n",
                       {{"individual", "i2"}}),
            "d.csv: individual 'i2' is not in the file (it has i1)");
}

}  // namespace
