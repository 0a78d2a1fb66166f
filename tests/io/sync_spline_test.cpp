// sync.spline: two cameras at 100 and 60 fps with different sync frames come out on one
// time base with the right times, a gap longer than max_gap stays missing (issue 3's
// check), shorter gaps are bridged, and the resampling equals scipy's natural spline.
#include <cmath>
#include <cstring>
#include <numbers>

#include <gtest/gtest.h>

#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/csv_writer.hpp>

#include "io_fixture.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::Points2D;
using kinelab::testing::TestContext;

// Landmark "a" moves on a straight line in time: u = 320 + 40 t, v = 240 - 25 t, t in s
// after the sync event. A natural spline reproduces a line exactly, so every resampled
// value must lie on it: a timing error of 0.001 frame would show as 0.04/fps px.
double line_u(double t) { return 320.0 + 40.0 * t; }
double line_v(double t) { return 240.0 - 25.0 * t; }
// Landmark "b" is smooth but not polynomial (compared with scipy).
double wave_u(double t) { return 300.0 + 30.0 * std::sin(2.0 * std::numbers::pi * 1.3 * t); }
double wave_v(double t) { return 200.0 + 20.0 * std::cos(2.0 * std::numbers::pi * 0.7 * t); }

Points2D camera(const std::string& name, double fps, std::int64_t first_frame, Eigen::Index frames, double sync_frame) {
  Points2D p;
  p.camera = name;
  p.landmarks = {"a", "b"};
  p.fps = fps;
  p.first_frame = first_frame;
  p.t0_s = static_cast<double>(first_frame) / fps;
  p.resize_missing(frames);
  for (Eigen::Index r = 0; r < frames; ++r) {
    const double t = (static_cast<double>(first_frame + r) - sync_frame) / fps;
    p.uv_px(r, 0) = line_u(t);
    p.uv_px(r, 1) = line_v(t);
    p.uv_px(r, 2) = wave_u(t);
    p.uv_px(r, 3) = wave_v(t);
  }
  return p;
}

void erase(Points2D& p, Eigen::Index landmark, Eigen::Index first_row, Eigen::Index rows) {
  for (Eigen::Index r = first_row; r < first_row + rows; ++r)
    p.uv_px(r, 2 * landmark) = p.uv_px(r, 2 * landmark + 1) = std::nan("");
}

kinelab::Value::Map sync_map(double left, double right) {
  return {{"left", kinelab::Value(left)}, {"right", kinelab::Value(right)}};
}

std::vector<std::shared_ptr<const Points2D>> run_sync(std::map<std::string, kinelab::Value> params,
                                                      const std::vector<Points2D>& cams, TestContext& ctx) {
  const auto plugin = kinelab::test::stock_plugin("sync_spline");
  std::vector<std::pair<std::string, kinelab::Data>> inputs;
  for (const auto& c : cams) inputs.emplace_back("points", kinelab::Data(std::make_shared<const Points2D>(c)));
  return plugin.run(std::move(params), inputs, ctx).all<Points2D>("points");
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SyncSpline, TwoRatesOneTimeBase) {
  // left: 100 fps, frames 0..299, sync event in frame 50 -> spans t = -0.5 .. 2.49 s.
  // right: 60 fps, frames 3..182, sync event in frame 23 -> spans t = -1/3 .. 2.65 s.
  Points2D left = camera("left", 100.0, 0, 300, 50.0);
  Points2D right = camera("right", 60.0, 3, 180, 23.0);
  erase(right, 0, 60, 15);   // frames 63..77: 15 missing > max_gap 10, stays missing
  erase(right, 0, 100, 5);   // frames 103..107: 5 missing <= 10, bridged
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto out = run_sync({{"sync_frames", sync_map(50, 23)}}, {left, right}, ctx);
  ASSERT_EQ(out.size(), 2u);
  const Points2D& l = *out[0];
  const Points2D& r = *out[1];
  EXPECT_EQ(l.camera, "left");
  EXPECT_EQ(r.camera, "right");
  // The union of the spans, -0.5 .. 2.65 s, at the highest rate (100 Hz): samples -50..265.
  for (const Points2D* p : {&l, &r}) {
    EXPECT_EQ(p->fps, 100.0);
    EXPECT_EQ(p->first_frame, -50);
    EXPECT_EQ(p->t0_s, -0.5);
    ASSERT_EQ(p->frames(), 316);
    EXPECT_EQ(p->landmarks, (std::vector<std::string>{"a", "b"}));
  }
  // left is already at 100 Hz: every sample falls on one of its frames and is copied
  // bit for bit; after its last frame (t > 2.49 s) it is missing.
  for (Eigen::Index row = 0; row < 316; ++row) {
    const Eigen::Index k = row - 50;
    if (k <= 249) {
      for (Eigen::Index c = 0; c < 4; ++c) ASSERT_TRUE(same_bits(l.uv_px(row, c), left.uv_px(row, c))) << row;
    } else {
      EXPECT_FALSE(l.has(row, 0)) << k;
      EXPECT_FALSE(l.has(row, 1)) << k;
    }
  }
  // right: sample k is at t = k/100 s, i.e. at frame 23 + 0.6 k.
  for (Eigen::Index row = 0; row < 316; ++row) {
    const Eigen::Index k = row - 50;
    const double t = static_cast<double>(k) / 100.0;
    const bool before_span = k < -33;             // frame 23 + 0.6 k < 3
    const bool in_long_gap = k >= 66 && k <= 91;  // strictly between frames 62 (k = 65) and 78 (k = 91.67)
    if (before_span) {
      EXPECT_FALSE(r.has(row, 0)) << k;
      EXPECT_FALSE(r.has(row, 1)) << k;
      continue;
    }
    EXPECT_TRUE(r.has(row, 1)) << k;  // "b" has no gaps
    if (in_long_gap) {
      EXPECT_FALSE(r.has(row, 0)) << "k " << k << " lies in the 15-frame gap";
      continue;
    }
    ASSERT_TRUE(r.has(row, 0)) << k;
    // On the line to 1e-9 px (values ~330 px, rounding ~1e-13): timing is right.
    EXPECT_NEAR(r.u(row, 0), line_u(t), 1e-9) << k;
    EXPECT_NEAR(r.v(row, 0), line_v(t), 1e-9) << k;
  }
  // Samples inside the bridged 5-frame gap (frames 103..107 = k 133..140) have values.
  for (Eigen::Index k = 134; k <= 140; ++k) EXPECT_TRUE(r.has(k + 50, 0)) << k;
}

TEST(SyncSpline, ResamplingEqualsScipyNaturalSpline) {
  // Independent reference: scipy.interpolate.CubicSpline(bc_type='natural') through the
  // right camera's samples of "b" at their times, evaluated at the common base's times.
  Points2D left = camera("left", 100.0, 0, 300, 50.0);
  Points2D right = camera("right", 60.0, 3, 180, 23.0);
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto out = run_sync({{"sync_frames", sync_map(50, 23)}}, {left, right}, ctx);
  const Points2D& r = *out[1];
  std::string knots = "t,y\n", query = "x\n";
  for (Eigen::Index i = 0; i < right.frames(); ++i) {
    kinelab::io::append_number(knots, (static_cast<double>(right.first_frame + i) - 23.0) / 60.0);
    knots += ",";
    kinelab::io::append_number(knots, right.u(i, 1));
    knots += "\n";
  }
  std::vector<Eigen::Index> rows;
  for (Eigen::Index row = 0; row < r.frames(); ++row)
    if (r.has(row, 1)) {
      rows.push_back(row);
      kinelab::io::append_number(query, static_cast<double>(row - 50) / 100.0);
      query += "\n";
    }
  ASSERT_EQ(rows.size(), 299u);  // k = -33..265
  kinelab::test::write_file(dir / "knots.csv", knots);
  kinelab::test::write_file(dir / "query.csv", query);
  const auto script = kinelab::test::source_dir() / "tests/io/scripts/natural_spline_reference.py";
  const auto result = kinelab::test::run({kinelab::test::python(), script.string(), (dir / "knots.csv").string(),
                                          (dir / "query.csv").string(), (dir / "ref.csv").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto ref = kinelab::io::read_csv(dir / "ref.csv");
  ASSERT_EQ(ref.rows, rows.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) worst = std::max(worst, std::fabs(r.u(rows[i], 1) - ref.at(i, 1)));
  // 1e-9 px on values of ~300 px (3e-12 relative): kinelab's knots are frame numbers, scipy's
  // are times; the natural spline is invariant under that affine change of abscissa, so the
  // two differ only by rounding in two well-conditioned tridiagonal solves.
  EXPECT_LT(worst, 1e-9);
  std::cout << "max |kinelab - scipy| " << worst << " px\n";
  // And the resampling is accurate: the interior error of a cubic spline is at most
  // (5/384) h^4 max|f''''| = 5/384 * (1/60)^4 * 30 * (2 pi 1.3)^4 = 1.3e-4 px (h = 1/60 s);
  // the natural end conditions add an O(h^2) error that dies out within a few knots.
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double t = static_cast<double>(rows[i] - 50) / 100.0;
    if (t > -1.0 / 3.0 + 0.2 && t < 2.65 - 0.2) {
      EXPECT_NEAR(r.u(rows[i], 1), wave_u(t), 2e-4) << t;
    }
  }
}

TEST(SyncSpline, RateMaxGapAndFractionalSyncFrames) {
  Points2D left = camera("left", 100.0, 0, 300, 50.0);
  Points2D right = camera("right", 60.0, 3, 180, 23.25);  // the event between frames 23 and 24
  erase(right, 0, 60, 15);
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto out =
      run_sync({{"sync_frames", sync_map(50, 23.25)}, {"rate", 50.0}, {"max_gap", 15}}, {left, right}, ctx);
  const Points2D& r = *out[1];
  EXPECT_EQ(r.fps, 50.0);
  EXPECT_EQ(r.first_frame, -25);  // -0.5 s at 50 Hz
  // right spans (3 - 23.25)/60 = -0.3375 .. (182 - 23.25)/60 = 2.6458 s: samples -16..132.
  EXPECT_EQ(r.frames(), 132 - (-25) + 1);
  EXPECT_FALSE(r.has(-17 + 25, 0));
  for (Eigen::Index k = -16; k <= 132; ++k) {
    const double t = static_cast<double>(k) / 50.0;
    ASSERT_TRUE(r.has(k + 25, 0)) << k;  // max_gap 15 bridges the 15-frame gap
    EXPECT_NEAR(r.u(k + 25, 0), line_u(t), 1e-9) << k;
  }
}

std::string data_error(std::map<std::string, kinelab::Value> params, const std::vector<Points2D>& cams) {
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  try {
    run_sync(std::move(params), cams, ctx);
  } catch (const kinelab::DataError& e) {
    return e.what();
  }
  return "";
}

TEST(SyncSpline, Refusals) {
  const Points2D left = camera("left", 100.0, 0, 30, 5.0);
  const Points2D right = camera("right", 60.0, 0, 20, 5.0);
  kinelab::Value::Map only_left{{"left", kinelab::Value(5)}};
  EXPECT_EQ(data_error({{"sync_frames", only_left}}, {left, right}),
            "camera 'right' has no entry in sync_frames; add `right: <frame that shows the sync event>`");
  kinelab::Value::Map extra{{"left", kinelab::Value(5)}, {"right", kinelab::Value(5)}, {"rigth", kinelab::Value(5)}};
  EXPECT_EQ(data_error({{"sync_frames", extra}}, {left, right}),
            "sync_frames names camera 'rigth', which is not among the inputs ('left', 'right')");
  EXPECT_EQ(data_error({{"sync_frames", sync_map(5, 5)}}, {left, left}),
            "two inputs are both camera 'left'; every camera must have its own name");
  EXPECT_EQ(data_error({{"sync_frames", sync_map(5, 5)}}, {}),
            "sync.spline received no Points2D; list the input stages under `inputs:`");
  const auto plugin = kinelab::test::stock_plugin("sync_spline");
  try {
    plugin.create({{"sync_frames", kinelab::Value(kinelab::Value::Map{})}});
    FAIL() << "empty sync_frames accepted";
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(e.param(), "sync_frames");
  }
  kinelab::Value::Map twice{{"left", kinelab::Value(5)}, {"left", kinelab::Value(6)}};
  EXPECT_THROW(plugin.create({{"sync_frames", twice}}), kinelab::ParamError);
}

TEST(SyncSpline, WarnsWhenSpansDoNotOverlap) {
  const Points2D left = camera("left", 100.0, 0, 30, 0.0);      // 0 .. 0.29 s
  const Points2D right = camera("right", 100.0, 0, 30, -100.0);  // 1.0 .. 1.29 s
  kinelab::test::TempDir dir;
  TestContext ctx(dir.path(), 2);
  const auto out = run_sync({{"sync_frames", sync_map(0, -100)}}, {left, right}, ctx);
  EXPECT_EQ(out[0]->frames(), 130);
  bool warned = false;
  for (const auto& line : kinelab::test::log_text(ctx)) warned = warned || line.rfind("warn: the cameras' recorded spans do not overlap", 0) == 0;
  EXPECT_TRUE(warned);
}

}  // namespace
