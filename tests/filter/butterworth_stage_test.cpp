// filter.butterworth's stage run directly (compiled from the plugin's sources) on Series and
// Points3D, with the testing kit's StageContext: the series port, series_names, the artifact.
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include <kinelab/math/butterworth.hpp>
#include <kinelab/math/residual_analysis.hpp>
#include <kinelab/testing.hpp>

#include "butterworth_stage.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab_filter::ButterworthSettings;
using kinelab_filter::ButterworthStage;
using kinelab_filter::CutoffMode;

// The testing kit's context, as the stage id "smooth" (which names its artifact), writing
// into a fresh folder.
struct SmoothContext {
  kinelab::test::TempDir dir;
  kinelab::testing::TestContext ctx{dir.path()};
  SmoothContext() { ctx.set_stage_id("smooth"); }
  // Every info line, one per line.
  std::string infos() const {
    std::string all;
    for (const auto& l : ctx.log_lines())
      if (l.level == kinelab::LogLevel::info) all += l.message + "\n";
    return all;
  }
};

std::shared_ptr<kinelab::SeriesSet> make_series() {
  auto s = std::make_shared<kinelab::SeriesSet>();
  s->fps = 100.0;
  s->series = {{"knee_angle", "deg", ""}, {"hip_angle", "deg", ""}, {"knee_flag", "1", ""}};
  s->values.resize(300, 3);
  for (Eigen::Index i = 0; i < 300; ++i) {
    const double t = static_cast<double>(i) / 100.0;
    s->values(i, 0) = 60.0 * std::sin(2 * std::numbers::pi * t) + 2.0 * std::sin(2 * std::numbers::pi * 31.0 * t);
    s->values(i, 1) = 30.0 * std::cos(2 * std::numbers::pi * 1.5 * t) + 1.5 * std::sin(2 * std::numbers::pi * 27.0 * t + 1.0);
    s->values(i, 2) = (i % 50 == 0) ? 1.0 : 0.0;
  }
  s->values(100, 1) = std::nan("");  // a gap in hip_angle
  return s;
}

TEST(FilterButterworthStage, FiltersTheSelectedSeriesAndPassesTheOthers) {
  const auto series = make_series();
  ButterworthSettings settings;
  settings.cutoff_hz = 6.0;
  settings.series_names = {"knee_angle", "hip_angle"};
  ButterworthStage stage(settings);
  kinelab::Inputs inputs;
  inputs.add("series", std::shared_ptr<const kinelab::SeriesSet>(series));
  SmoothContext smooth;
  auto& ctx = smooth.ctx;
  const kinelab::Outputs out = stage.run(inputs, ctx);
  ASSERT_EQ(out.items().size(), 1u);
  ASSERT_EQ(out.items()[0].first, "series");
  const auto& filtered = *std::get<std::shared_ptr<const kinelab::SeriesSet>>(out.items()[0].second);
  const auto design = kinelab::math::design_zero_lag_butterworth(4, 6.0, 100.0);
  const Eigen::VectorXd knee = kinelab::math::filtfilt(design, series->values.col(0));
  const Eigen::VectorXd hip = kinelab::math::filtfilt(design, series->values.col(1));
  for (Eigen::Index i = 0; i < 300; ++i) {
    EXPECT_EQ(filtered.values(i, 0), knee[i]);
    if (i == 100) {
      EXPECT_TRUE(std::isnan(filtered.values(i, 1)));
    } else {
      EXPECT_EQ(filtered.values(i, 1), hip[i]);
    }
    EXPECT_EQ(filtered.values(i, 2), series->values(i, 2));  // not selected: unchanged
  }
  // The input was not modified (a new object was made).
  EXPECT_NE(series->values(1, 0), filtered.values(1, 0));
  EXPECT_TRUE(ctx.artifacts().empty());  // fixed cutoff: no artifact
  EXPECT_NE(smooth.infos().find("cutoff 6 Hz"), std::string::npos) << smooth.infos();
}

TEST(FilterButterworthStage, AutoCutoffPerSeriesIsWrittenAsAnArtifact) {
  const auto series = make_series();
  ButterworthSettings settings;
  settings.mode = CutoffMode::automatic;
  settings.series_names = {"knee_angle"};
  ButterworthStage stage(settings);
  kinelab::Inputs inputs;
  inputs.add("series", std::shared_ptr<const kinelab::SeriesSet>(series));
  SmoothContext smooth;
  auto& ctx = smooth.ctx;
  stage.run(inputs, ctx);
  ASSERT_EQ(ctx.artifacts().size(), 1u);
  ASSERT_EQ(ctx.artifacts()[0].name, "smooth_cutoffs.csv");
  const std::string csv = kinelab::test::read_file(ctx.artifacts()[0].path);
  const auto ra = kinelab::math::residual_analysis({series->values.col(0)}, 100.0);
  ASSERT_TRUE(ra.chosen_cutoff_hz);
  std::ostringstream want;
  want.precision(10);
  want << "knee_angle," << *ra.chosen_cutoff_hz << ',';
  EXPECT_NE(csv.find(want.str()), std::string::npos) << csv;
  EXPECT_EQ(csv.find("knee_flag"), std::string::npos);
  // 1 Hz signal, 31 Hz disturbance: the cutoff lies between them.
  EXPECT_GT(*ra.chosen_cutoff_hz, 1.0);
  EXPECT_LT(*ra.chosen_cutoff_hz, 31.0);
}

TEST(FilterButterworthStage, RejectsMissingInputsUnknownSeriesAndNoFrameRate) {
  SmoothContext smooth;
  auto& ctx = smooth.ctx;
  ButterworthStage plain(ButterworthSettings{});
  EXPECT_THROW(plain.run(kinelab::Inputs{}, ctx), kinelab::DataError);

  ButterworthSettings named;
  named.series_names = {"ankle_angle"};
  ButterworthStage stage(named);
  kinelab::Inputs inputs;
  inputs.add("series", std::shared_ptr<const kinelab::SeriesSet>(make_series()));
  EXPECT_THROW(stage.run(inputs, ctx), kinelab::DataError);

  auto no_rate = make_series();
  no_rate->fps = 0.0;
  kinelab::Inputs bad;
  bad.add("series", std::shared_ptr<const kinelab::SeriesSet>(no_rate));
  EXPECT_THROW(plain.run(bad, ctx), kinelab::DataError);
}

TEST(FilterButterworthStage, ALandmarkMissingInOneCoordinateIsMissingInAll) {
  auto points = std::make_shared<kinelab::Points3D>();
  points->landmarks = {"right_toe"};
  points->fps = 100.0;
  points->resize_missing(50);
  for (Eigen::Index f = 0; f < 50; ++f) points->at(f, 0) = Eigen::Vector3d(0.01 * f, 0.1, 0.2);
  points->xyz_m(20, 1) = std::nan("");  // only Y missing in frame 20
  ButterworthStage stage(ButterworthSettings{});
  kinelab::Inputs inputs;
  inputs.add("points", std::shared_ptr<const kinelab::Points3D>(points));
  SmoothContext smooth;
  auto& ctx = smooth.ctx;
  const auto out = stage.run(inputs, ctx);
  const auto& p = *std::get<std::shared_ptr<const kinelab::Points3D>>(out.items()[0].second);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(p.xyz_m(20, k))) << k;
  EXPECT_FALSE(p.has(20, 0));
  EXPECT_TRUE(p.has(19, 0) && p.has(21, 0));
}

}  // namespace
