// Numbers without float noise in what export.csv writes: time_s columns and events.csv
// carry times with 15 significant digits (t0 + frame / fps = 0.060000000000000005 is written
// 0.06), series values take `series_decimals`, and input.points3d still reads the points
// file back to the same fps and t0.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <kinelab/io/csv_table.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/io/points3d_csv.hpp>

#include "io_fixture.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::testing::TestContext;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 100 Hz from frame 1: t0 = 0.01 s, and t0 + 5 / 100.0 is 0.060000000000000005 in doubles.
std::shared_ptr<const kinelab::SeriesSet> series_from_frame_1() {
  auto s = std::make_shared<kinelab::SeriesSet>();
  s->fps = 100.0;
  s->first_frame = 1;
  s->t0_s = 0.01;
  s->series = {{"knee", "deg", "knee angle"}};
  s->values.resize(7, 1);
  s->values << 1.0 / 3.0, kNaN, -2.25, 10.0, 0.125, 2.0 / 3.0, -0.004;
  return s;
}

std::string line(const std::string& text, std::size_t n) {
  std::size_t begin = 0;
  for (std::size_t i = 0; i < n; ++i) begin = text.find('\n', begin) + 1;
  return text.substr(begin, text.find('\n', begin) - begin);
}

TEST(ExportCsvNumbers, TimesCarryNoFloatNoise) {
  const auto s = series_from_frame_1();
  ASSERT_EQ(kinelab::number_text(s->time_s(5)), "0.060000000000000005");  // the noise this is about
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path());
  auto events = std::make_shared<kinelab::EventList>();
  events->events = {{"touchdown", s->time_s(5), "from a frame"}};
  const auto exporter = kinelab::test::stock_plugin("export_csv");
  exporter.run({},
                            {{"series", kinelab::Data(s)},
                             {"events", kinelab::Data(std::shared_ptr<const kinelab::EventList>(events))}},
                            ctx);
  const std::string series = kinelab::test::read_file(dir / "series.csv");
  EXPECT_EQ(line(series, 0), "frame,time_s,knee");
  EXPECT_EQ(line(series, 6), "6,0.06,0.6666666666666666");  // values keep every digit
  EXPECT_EQ(series.find("0000000000"), std::string::npos) << series;
  EXPECT_EQ(kinelab::test::read_file(dir / "events.csv"), "time_s,event,detail\n0.06,touchdown,from a frame\n");
  EXPECT_NE(kinelab::test::read_file(dir / "series.json").find("\"t0_s\": 0.01,"), std::string::npos);
}

TEST(ExportCsvNumbers, SeriesDecimals) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path());
  const auto exporter = kinelab::test::stock_plugin("export_csv");
  exporter.run({{"series_decimals", kinelab::Value(2)}},
                            {{"series", kinelab::Data(series_from_frame_1())}}, ctx);
  EXPECT_EQ(kinelab::test::read_file(dir / "series.csv"),
            "frame,time_s,knee\n1,0.01,0.33\n2,0.02,\n3,0.03,-2.25\n4,0.04,10.00\n5,0.05,0.13\n6,0.06,0.67\n"
            "7,0.07,0.00\n");
}

TEST(ExportCsvNumbers, SeriesDecimalsAreRanged) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path());
  const auto exporter = kinelab::test::stock_plugin("export_csv");
  EXPECT_ANY_THROW(exporter.run({{"series_decimals", kinelab::Value(16)}},
                                             {{"series", kinelab::Data(series_from_frame_1())}}, ctx));
}

TEST(ExportCsvNumbers, PointsTimeColumnHasNoNoiseAndReadsBackToTheSameTimeBase) {
  auto p = std::make_shared<kinelab::Points3D>();
  p->landmarks = {"toe"};
  p->fps = 100.0;
  p->first_frame = 1;
  p->t0_s = 0.01;
  p->resize_missing(40);
  for (Eigen::Index f = 0; f < 40; ++f) p->at(f, 0) = Eigen::Vector3d(0.1 * static_cast<double>(f), 1.0 / 3.0, -0.5);
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path());
  const auto exporter = kinelab::test::stock_plugin("export_csv");
  exporter.run({{"residuals", kinelab::Value(false)}},
                            {{"points", kinelab::Data(std::shared_ptr<const kinelab::Points3D>(p))}}, ctx);
  const std::string text = kinelab::test::read_file(dir / "points3d.csv");
  EXPECT_EQ(line(text, 6).substr(0, 7), "6,0.06,");
  const auto table = kinelab::io::read_csv(dir / "points3d.csv");
  for (std::size_t r = 0; r < table.rows; ++r) {
    const std::string time = line(text, r + 1).substr(line(text, r + 1).find(',') + 1);
    EXPECT_LE(time.substr(0, time.find(',')).size(), 4u) << line(text, r + 1);  // "0.4", "0.06", never 0.0600...05
  }
  kinelab::io::Points3dReadReport report;
  const auto back = kinelab::io::read_points3d_csv(table, {}, &report);
  EXPECT_TRUE(report.time_exact);
  EXPECT_EQ(back.fps, 100.0);
  EXPECT_EQ(back.t0_s, 0.01);
  EXPECT_EQ(back.time_s(5), p->time_s(5));  // the same doubles as before the round trip
}

}  // namespace
