// export.csv and input.points3d: files and layouts, the exact round trip through both
// plugins, series with units in the JSON sidecar (checked with Python's json module).
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <kinelab/io/csv_table.hpp>

#include "io_fixture.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::Points3D;
using kinelab::SeriesSet;
using kinelab::testing::TestContext;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::shared_ptr<const Points3D> sample_points(double fps) {
  auto p = std::make_shared<Points3D>();
  p->landmarks = {"right_hip", "right_knee"};
  p->fps = fps;
  p->first_frame = -3;
  p->t0_s = -3.0 / fps;
  p->resize_missing(400);
  std::mt19937 rng(99);
  std::normal_distribution<double> n(0.0, 1.0);
  for (Eigen::Index f = 0; f < 400; ++f)
    for (Eigen::Index l = 0; l < 2; ++l) {
      if ((f + l) % 17 == 0) continue;
      p->at(f, l) = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.7;
      p->residual_px(f, l) = std::fabs(n(rng));
      p->cameras_used(f, l) = static_cast<std::uint8_t>(2 + (f % 3));
    }
  return p;
}

std::shared_ptr<const SeriesSet> sample_series(const std::string& name, double fps, std::int64_t first) {
  auto s = std::make_shared<SeriesSet>();
  s->fps = fps;
  s->first_frame = first;
  s->t0_s = static_cast<double>(first) / fps;
  s->series = {{name, "deg", name + " angle"}};
  s->values.resize(3, 1);
  s->values << 1.5, kNaN, -2.25;
  return s;
}

TEST(ExportCsv, RoundTripThroughInputPoints3dIsExact) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto points = sample_points(60000.0 / 1001.0);
  const auto exporter = kinelab::test::stock_plugin("export_csv");
  exporter.run({{"prefix", "trial1_"}}, {{"points", kinelab::Data(points)}}, ctx);
  EXPECT_EQ(kinelab::test::artifact_names(ctx), (std::vector<std::string>{"trial1_points3d.csv", "trial1_points3d_residuals.csv"}));
  const std::string text = kinelab::test::read_file(dir / "trial1_points3d.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "frame,time_s,right_hip_X,right_hip_Y,right_hip_Z,right_knee_X,right_knee_Y,right_knee_Z");
  const std::string residuals = kinelab::test::read_file(dir / "trial1_points3d_residuals.csv");
  EXPECT_EQ(residuals.substr(0, residuals.find('\n')),
            "frame,time_s,right_hip_residual_px,right_hip_cameras,right_knee_residual_px,right_knee_cameras");

  const auto reader = kinelab::test::stock_plugin("input_points3d");
  TestContext ctx2(dir.path(), 2);
  const auto out = reader.run({{"file", (dir / "trial1_points3d.csv").string()},
                                              {"residuals", (dir / "trial1_points3d_residuals.csv").string()}},
                                             {}, ctx2);
  const auto back = out.all<Points3D>("points").at(0);
  EXPECT_EQ(back->landmarks, points->landmarks);
  EXPECT_EQ(back->first_frame, -3);
  EXPECT_EQ(std::memcmp(&back->fps, &points->fps, sizeof(double)), 0) << back->fps;
  EXPECT_EQ(std::memcmp(&back->t0_s, &points->t0_s, sizeof(double)), 0) << back->t0_s;
  ASSERT_EQ(back->frames(), points->frames());
  for (Eigen::Index f = 0; f < points->frames(); ++f)
    for (Eigen::Index l = 0; l < 2; ++l) {
      ASSERT_EQ(back->has(f, l), points->has(f, l)) << f;
      if (points->has(f, l)) {
        ASSERT_EQ(std::memcmp(back->xyz_m.data() + f * 6 + 3 * l, points->xyz_m.data() + f * 6 + 3 * l, 24), 0) << f;
        ASSERT_EQ(back->residual_px(f, l), points->residual_px(f, l)) << f;
      }
      ASSERT_EQ(back->cameras_used(f, l), points->cameras_used(f, l));
    }
}

TEST(ExportCsv, SeriesGoToOneFilePerTimeBaseWithJsonUnits) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto exporter = kinelab::test::stock_plugin("export_csv");
  exporter.run({{"prefix", "out/"}},
                            {{"series", kinelab::Data(sample_series("knee", 100.0, 0))},
                             {"series", kinelab::Data(sample_series("hip", 100.0, 2))},
                             {"series", kinelab::Data(sample_series("ankle", 50.0, 0))}},
                            ctx);
  EXPECT_EQ(kinelab::test::artifact_names(ctx), (std::vector<std::string>{"out/series.csv", "out/series.json", "out/series_2.csv",
                                                       "out/series_2.json"}));
  EXPECT_EQ(kinelab::test::read_file(dir / "out/series.csv"),
            "frame,time_s,knee,hip\n0,0,1.5,\n1,0.01,,\n2,0.02,-2.25,1.5\n3,0.03,,\n4,0.04,,-2.25\n");
  EXPECT_EQ(kinelab::test::read_file(dir / "out/series_2.csv"), "frame,time_s,ankle\n0,0,1.5\n1,0.02,\n2,0.04,-2.25\n");
  // The sidecar is valid JSON with each column's unit (read by Python's json module).
  const auto r = kinelab::test::run(
      {kinelab::test::python(), "-c",
       "import json,sys; d=json.load(open(sys.argv[1])); "
       "print(d['file'], d['fps'], d['first_frame'], d['frames'], [(c['name'], c['unit']) for c in d['columns']])",
       (dir / "out/series.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "series.csv 100 0 5 [('frame', '1'), ('time_s', 's'), ('knee', 'deg'), ('hip', 'deg')]\n");
}

TEST(ExportCsv, Refusals) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto exporter = kinelab::test::stock_plugin("export_csv");
  try {
    exporter.run({}, {}, ctx);
    FAIL() << "nothing to write accepted";
  } catch (const kinelab::DataError& e) {
    EXPECT_STREQ(e.what(), "export.csv received nothing to write; list a stage that gives Points3D, Series or "
                           "Events under `inputs:`");
  }
  try {
    exporter.run({},
                              {{"series", kinelab::Data(sample_series("knee", 100.0, 0))},
                               {"series", kinelab::Data(sample_series("knee", 100.0, 0))}},
                              ctx);
    FAIL() << "duplicate series names accepted";
  } catch (const kinelab::DataError& e) {
    EXPECT_STREQ(e.what(), "two inputs both give a series named 'knee'; give the stages different `name`s");
  }
  EXPECT_THROW(exporter.create({{"prefix", "../x"}}), kinelab::ParamError);
  EXPECT_THROW(exporter.create({{"prefix", "/tmp/x"}}), kinelab::ParamError);
}

TEST(InputPoints3d, NeedsFpsWithoutTimeColumn) {
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "p.csv", "frame,a_X,a_Y,a_Z\n0,1,2,3\n");
  TestContext ctx(dir.path(), 2);
  const auto reader = kinelab::test::stock_plugin("input_points3d");
  try {
    reader.run({{"file", (dir / "p.csv").string()}}, {}, ctx);
    FAIL() << "no fps accepted";
  } catch (const kinelab::DataError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "p.csv").string() + ": the file has no time_s column; set `fps` to the frame rate");
  }
  const auto out = reader.run({{"file", (dir / "p.csv").string()}, {"fps", 200}, {"units", "mm"}},
                                             {}, ctx);
  const auto p = out.all<Points3D>("points").at(0);
  EXPECT_EQ(p->fps, 200.0);
  EXPECT_DOUBLE_EQ(p->at(0, 0).y(), 0.002);
}

}  // namespace

namespace {

// `decimals: 6` writes positions with 6 digits after the point (within half a micrometre
// of the exact value) and residuals with 4; events go to events.csv in time order.
TEST(ExportCsv, DecimalsAndEvents) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto points = sample_points(100.0);
  auto events = std::make_shared<kinelab::EventList>();
  events->events = {{"touchdown", 0.9, "right_toe, low"}, {"takeoff", 0.3, "left_toe"}};
  const auto exporter = kinelab::test::stock_plugin("export_csv");
  exporter.run({{"decimals", kinelab::Value(6)}},
                            {{"points", kinelab::Data(points)},
                             {"events", kinelab::Data(std::shared_ptr<const kinelab::EventList>(events))}},
                            ctx);
  const auto table = kinelab::io::read_csv(dir / "points3d.csv");
  ASSERT_EQ(table.rows, 400u);
  for (std::size_t r = 0; r < table.rows; ++r)
    for (Eigen::Index l = 0; l < 2; ++l)
      for (int a = 0; a < 3; ++a) {
        const double want = points->xyz_m(static_cast<Eigen::Index>(r), 3 * l + a);
        const double got = table.at(r, 2 + static_cast<std::size_t>(3 * l + a));
        if (std::isnan(want)) {
          EXPECT_TRUE(std::isnan(got));
        } else {
          EXPECT_LE(std::abs(got - want), 0.5e-6 + 1e-15);
        }
      }
  const std::string text = kinelab::test::read_file(dir / "points3d.csv");
  const auto second = text.substr(text.find('\n') + 1, text.find('\n', text.find('\n') + 1) - text.find('\n') - 1);
  const auto cell = second.substr(second.rfind(',') + 1);  // the row's last Z
  EXPECT_EQ(cell.size() - cell.find('.') - 1, 6u) << second;
  EXPECT_EQ(kinelab::test::read_file(dir / "events.csv"),
            "time_s,event,detail\n0.3,takeoff,left_toe\n0.9,touchdown,\"right_toe, low\"\n");
}

}  // namespace
