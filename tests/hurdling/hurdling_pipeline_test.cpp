// The stock hurdling analysis (configs/hurdling.yaml, what scripts/demo runs) on the sample
// capture, checked against the generator's truth (data/hurdling/truth/): the whole chain
// input.points2d x2 -> calibrate.dlt -> sync.spline -> reconstruct.dlt -> filter.butterworth
// -> metric.relative_angle / metric.euler / events.detect -> export.csv.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <kinelab/io/csv_table.hpp>

#include "support/test_support.hpp"

namespace {

using kinelab::io::CsvTable;
using kinelab::io::read_csv;
namespace fs = std::filesystem;

// Rows keyed by time in units of 1e-4 s (both files are on the 100 Hz base, t = 0 at sync).
std::map<long, std::size_t> rows_by_time(const CsvTable& t) {
  std::map<long, std::size_t> out;
  const auto c = t.column("time_s").value();
  for (std::size_t r = 0; r < t.rows; ++r) out[std::lround(t.at(r, c) * 1e4)] = r;
  return out;
}

class HurdlingPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new kinelab::test::TempDir();
    const auto r = kinelab::test::run_kinelab(
        {"run", (kinelab::test::source_dir() / "configs/hurdling.yaml").string(), "--out", out_->path().string()});
    exit_code_ = r.exit_code;
    err_ = r.err;
  }
  static void TearDownTestSuite() { delete out_; }
  void SetUp() override { ASSERT_EQ(exit_code_, 0) << err_; }
  static fs::path truth(const std::string& f) { return kinelab::test::source_dir() / "data/hurdling/truth" / f; }
  static fs::path result(const std::string& f) { return out_->path() / f; }

  static kinelab::test::TempDir* out_;
  static int exit_code_;
  static std::string err_;
};
kinelab::test::TempDir* HurdlingPipeline::out_ = nullptr;
int HurdlingPipeline::exit_code_ = -1;
std::string HurdlingPipeline::err_;

TEST_F(HurdlingPipeline, WritesEveryResultAndTheRunRecord) {
  for (const char* f : {"calibration.yaml", "dlt_coefs.csv", "calibration_residuals.csv", "points3d.csv",
                        "points3d_residuals.csv", "series.csv", "series.json", "events.csv", "run.log", "run.json"})
    EXPECT_TRUE(fs::is_regular_file(result(f))) << f;
}

// 3D error against the truth. Image noise is 0.5 px at 8-15 m with f ~ 1900 px, i.e.
// 2-4 mm per pixel in the image plane; two views 66 deg apart give a propagated 3D error of
// ~3-4 mm (the sample README's independent numpy pipeline: median 3.8 mm). The 10 Hz filter
// lowers the noise but rounds the fastest instants (touchdowns), so the tail is looser.
TEST_F(HurdlingPipeline, ReconstructsTheTruthWithinTheNoise) {
  const auto got = read_csv(result("points3d.csv"));
  const auto want = read_csv(truth("points3d.csv"));
  const auto want_rows = rows_by_time(want);
  const auto t = got.column("time_s").value();
  std::vector<double> errors_m;
  for (std::size_t r = 0; r < got.rows; ++r) {
    auto w = want_rows.find(std::lround(got.at(r, t) * 1e4));
    if (w == want_rows.end()) continue;
    for (std::size_t c = 0; c < got.columns; ++c) {
      const auto& name = got.names()[c];
      if (name.size() < 2 || name.substr(name.size() - 2) != "_X") continue;
      const auto base = name.substr(0, name.size() - 2);
      if (std::isnan(got.at(r, c))) continue;
      double e2 = 0;
      for (const char* axis : {"_X", "_Y", "_Z"}) {
        const double d = got.at(r, got.column(base + axis).value()) - want.at(w->second, want.column(base + axis).value());
        e2 += d * d;
      }
      errors_m.push_back(std::sqrt(e2));
    }
  }
  ASSERT_GT(errors_m.size(), 1500u);  // 118 of 120 frames x 15 landmarks, less the short gaps
  std::sort(errors_m.begin(), errors_m.end());
  const double median_mm = 1e3 * errors_m[errors_m.size() / 2];
  const double p95_mm = 1e3 * errors_m[errors_m.size() * 95 / 100];
  RecordProperty("median_error_mm", std::to_string(median_mm));
  EXPECT_LT(median_mm, 5.0);
  EXPECT_LT(p95_mm, 20.0);
}

// Paper Fig. 11: the takeoff knee is ~160 deg at takeoff, ~45 deg about 0.4 s later.
// Truth (README): 160.0 deg at t = 0.30 s, minimum 45.0 deg at 0.70 s. Angle error from
// 3-4 mm point errors over ~0.46 m segments is ~0.5 deg per segment, ~1 deg for the angle.
TEST_F(HurdlingPipeline, KneeAngleFollowsTheTruthAndThePapersShape) {
  const auto got = read_csv(result("series.csv"));
  const auto want = read_csv(truth("knee_angle.csv"));
  const auto want_rows = rows_by_time(want);
  const auto t = got.column("time_s").value();
  const auto k = got.column("knee_angle").value();
  const auto kw = want.column("knee_angle_deg").value();
  double sum2 = 0, worst = 0, min_deg = 1e9, min_t = 0, at_takeoff = NAN;
  int n = 0;
  for (std::size_t r = 0; r < got.rows; ++r) {
    const double v = got.at(r, k);
    if (std::isnan(v)) continue;
    auto w = want_rows.find(std::lround(got.at(r, t) * 1e4));
    ASSERT_NE(w, want_rows.end());
    const double d = v - want.at(w->second, kw);
    sum2 += d * d;
    worst = std::max(worst, std::abs(d));
    ++n;
    const double ts = got.at(r, t);
    if (ts > 0.3 && ts < 0.9 && v < min_deg) {
      min_deg = v;
      min_t = ts;
    }
    if (std::lround(ts * 100) == 30) at_takeoff = v;
  }
  ASSERT_GT(n, 110);
  EXPECT_LT(std::sqrt(sum2 / n), 1.5);
  EXPECT_LT(worst, 4.0);
  EXPECT_NEAR(at_takeoff, 160.0, 3.0);
  EXPECT_NEAR(min_deg, 45.0, 3.0);
  EXPECT_NEAR(min_t, 0.70, 0.03);
}

// The thigh's Euler angles (paper Fig. 12, intrinsic X-Y-X). A running thigh keeps its x
// axis near -X, i.e. Psi near 180 deg: close to the sequence's gimbal lock, where only
// Theta - Phi is well defined and Theta and Phi alone may swing fast. So continuity is
// checked on the orientation they describe: consecutive frames (10 ms apart) must differ
// by a small rotation (the thigh turns well under 1000 deg/s), and no angle may jump by a
// full turn (unwrapping).
TEST_F(HurdlingPipeline, ThighEulerAnglesDescribeAContinuousMotion) {
  const auto got = read_csv(result("series.csv"));
  const auto flag = got.column("thigh_flag").value();
  const auto th = got.column("thigh_theta").value(), ps = got.column("thigh_psi").value(),
             ph = got.column("thigh_phi").value();
  const double deg = M_PI / 180.0;
  auto rotation = [&](std::size_t r) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(got.at(r, th) * deg, Eigen::Vector3d::UnitX()) *
                           Eigen::AngleAxisd(got.at(r, ps) * deg, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(got.at(r, ph) * deg, Eigen::Vector3d::UnitX()));
  };
  std::optional<std::size_t> prev;
  int frames = 0;
  for (std::size_t r = 0; r < got.rows; ++r) {
    if (got.at(r, flag) == 2) continue;  // no data at the ends of the right camera's span
    EXPECT_EQ(got.at(r, flag), 0) << "row " << r;
    ASSERT_FALSE(std::isnan(got.at(r, th)) || std::isnan(got.at(r, ps)) || std::isnan(got.at(r, ph))) << "row " << r;
    ++frames;
    if (prev) {
      const Eigen::Matrix3d d = rotation(*prev).transpose() * rotation(r);
      const double step_deg = std::acos(std::clamp((d.trace() - 1.0) / 2.0, -1.0, 1.0)) / deg;
      EXPECT_LT(step_deg, 10.0) << "row " << r;
      for (auto c : {th, ps, ph}) EXPECT_LT(std::abs(got.at(r, c) - got.at(*prev, c)), 180.0) << "row " << r;
    }
    prev = r;
  }
  EXPECT_GT(frames, 110);
}

// Contacts of the left (takeoff) toe. The rule needs the toe below 5 cm and slow, so a
// detected contact starts a little after the true touchdown and ends a little before the
// true takeoff: within 3 frames (0.03 s) of the generator's event times.
TEST_F(HurdlingPipeline, DetectsTheTakeoffAndTheTrailLegTouchdown) {
  const std::string events = kinelab::test::read_file(result("events.csv"));
  auto time_of = [&](const std::string& kind, double near_s) {
    double best = NAN;
    std::size_t pos = events.find('\n') + 1;
    while (pos < events.size()) {
      const auto end = events.find('\n', pos);
      const auto line = events.substr(pos, end - pos);
      const auto c1 = line.find(',');
      const auto c2 = line.find(',', c1 + 1);
      if (line.substr(c1 + 1, c2 - c1 - 1) == kind) {
        const double ts = std::stod(line.substr(0, c1));
        if (std::isnan(best) || std::abs(ts - near_s) < std::abs(best - near_s)) best = ts;
      }
      if (end == std::string::npos) break;
      pos = end + 1;
    }
    return best;
  };
  EXPECT_NEAR(time_of("takeoff", 0.30), 0.30, 0.03) << events;
  EXPECT_NEAR(time_of("touchdown", 0.90), 0.90, 0.03) << events;
}

TEST_F(HurdlingPipeline, CalibrationResidualsAreAtTheControlPointNoise) {
  // Control points carry 0.3 px noise per axis; the per-point RMS residual of an
  // 11-parameter fit to 24 points is ~0.3*sqrt(2)*sqrt(1 - 11/48) = 0.37 px.
  const std::string yaml = kinelab::test::read_file(result("calibration.yaml"));
  std::size_t pos = 0;
  int cameras = 0;
  while ((pos = yaml.find("rms_residual_px:", pos)) != std::string::npos) {
    const double v = std::stod(yaml.substr(pos + 16));
    EXPECT_GT(v, 0.2);
    EXPECT_LT(v, 0.6);
    ++cameras;
    ++pos;
  }
  EXPECT_EQ(cameras, 2);
}

}  // namespace
