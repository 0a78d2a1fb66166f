// The report's sections against data built here with known answers: truth error, sync
// offsets from a sync.json, the table of measures, the gimbal-lock numbers, the figures
// chosen among the run's artifacts.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/io/csv_table.hpp>

#include "findings_sections.hpp"
#include "measures_table.hpp"
#include "orientation_error.hpp"
#include "quality_sections.hpp"
#include "report_builder.hpp"
#include "support/test_support.hpp"

namespace {

using namespace kinelab_report;

bool has_text(const Section& s, const std::string& text) {
  for (const auto& p : s.paragraphs)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

kinelab::Points3D line_points(double offset_m) {
  kinelab::Points3D p;
  p.landmarks = {"a", "b"};
  p.fps = 100;
  p.t0_s = 0;
  p.resize_missing(50);
  for (int f = 0; f < 50; ++f) {
    p.at(f, 0) = Eigen::Vector3d(0.01 * f + offset_m, 1.0, 0.0);
    p.at(f, 1) = Eigen::Vector3d(0.01 * f, 1.0, offset_m);
  }
  return p;
}

TEST(ReportQuality, LandmarkRmseOfAKnownOffset) {
  const auto truth = line_points(0.0);
  const auto measured = line_points(0.003);  // 3 mm off in X for a, in Z for b, in every frame
  const auto rmse = landmark_rmse_m(measured, truth);
  EXPECT_NEAR(rmse.at("a"), 0.003, 1e-12);
  EXPECT_NEAR(rmse.at("b"), 0.003, 1e-12);
}

TEST(ReportQuality, SyncOffsetsAsTheFileHasThem) {
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "sync.json",
                            R"({"method": "m", "reference": "left", "cameras": [
    {"camera": "left", "reference": true, "determined": true, "offset_frames": 0, "uncertainty_frames": 0,
     "sync_frame_used": 12, "residual_before_px": 1.25, "residual_after_px": 1.25, "points": 10, "curve": []},
    {"camera": "right", "reference": false, "determined": true, "offset_frames": 0.3794, "uncertainty_frames": 0.0123,
     "sync_frame_used": 7, "residual_before_px": 4.5, "residual_after_px": 1.31, "points": 10, "curve": [[0, 1]]}]})");
  const Section s = sync_section(dir / "sync.json");
  ASSERT_EQ(s.tables.size(), 1u);
  ASSERT_EQ(s.tables[0].rows.size(), 2u);
  EXPECT_EQ(s.tables[0].rows[1], (std::vector<std::string>{"right", "no", "7.00", "0.379", "0.012", "4.50", "1.31"}));
  kinelab::test::write_file(dir / "bad.json", "{\"cameras\": 3}");
  EXPECT_THROW(sync_section(dir / "bad.json"), kinelab::DataError);
}

TEST(ReportMeasures, OneRowPerMeasureWithItsUnitAndHow) {
  auto t = std::make_shared<kinelab::SeriesSet>();
  t->fps = 1;
  t->series = {{"takeoff_distance", "m", "left toe to the hurdle at takeoff"}, {"flight_time", "s", "takeoff to landing"}};
  t->values.resize(1, 2);
  t->values << 2.1049, 0.36;
  const Table table = measures_table({t}, {});
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"takeoff_distance", "2.10", "m", "left toe to the hurdle at takeoff"}));
  EXPECT_EQ(table.rows[1], (std::vector<std::string>{"flight_time", "0.360", "s", "takeoff to landing"}));
  auto two_rows = std::make_shared<kinelab::SeriesSet>(*t);
  two_rows->values.resize(2, 2);
  EXPECT_THROW(measures_table({two_rows}, {}), kinelab::DataError);
}

TEST(ReportGimbal, TheNumbersOfTheExplanationComeFromTheSeries) {
  // Θ swings ±40° around 30°, Φ = Θ − 10° (so Θ − Φ is 10° throughout), Ψ from 170° to 176°.
  auto s = std::make_shared<kinelab::SeriesSet>();
  s->fps = 100;
  s->series = {{"th", "deg", ""}, {"ps", "deg", ""}, {"ph", "deg", ""}};
  s->values.resize(101, 3);
  for (int f = 0; f <= 100; ++f) {
    const double t = f / 100.0;
    s->values(f, 0) = 30.0 + 40.0 * std::sin(2 * std::numbers::pi * t);
    s->values(f, 1) = 170.0 + 6.0 * t;
    s->values(f, 2) = s->values(f, 0) - 10.0;
  }
  const SeriesLookup lookup({s});
  const EventTimes events({}, {});
  const GimbalSpec g = read_gimbal(kinelab::Value(kinelab::Value::Map{
      {"euler", kinelab::Value::List{"th", "ps", "ph"}}, {"from", 0.0}, {"to", 1.0}}));
  const Section sec = gimbal_section(g, lookup, events, {});
  ASSERT_EQ(sec.paragraphs.size(), 2u);  // the explanation, then this run's numbers
  EXPECT_TRUE(has_text(sec, "Ψ (ps) lies between 170.0° and 176.0°")) << sec.paragraphs[1];
  EXPECT_TRUE(has_text(sec, "Θ − Φ over 0.0°")) << sec.paragraphs[1];
  // Every sample is near the lock; Θ's total variation is 4 × 40° = 160° over 100 steps
  // (the samples hit both extremes), so 1.6° a step, and Θ − Φ does not move.
  EXPECT_TRUE(has_text(sec, "within 15.0° of 180° in 101 of 101 samples; there Θ moves on average 1.6°"))
      << sec.paragraphs[1];
  EXPECT_TRUE(has_text(sec, "while Θ − Φ moves only 0.0°")) << sec.paragraphs[1];
  EXPECT_TRUE(has_text(sec, "This is gimbal lock"));
  EXPECT_TRUE(has_text(sec, "Θ (th) ranges over 80.0°")) << sec.paragraphs[1];
  ASSERT_EQ(sec.charts.size(), 1u);
  EXPECT_NE(sec.charts[0].left_svg.find("<svg"), std::string::npos);
  EXPECT_EQ(wrapped_difference_deg(170.0, -170.0), -20.0);
  EXPECT_EQ(wrapped_difference_deg(-170.0, 170.0), 20.0);
  EXPECT_THROW(read_gimbal(kinelab::Value(kinelab::Value::Map{{"euler", kinelab::Value::List{"th"}}})),
               kinelab::ParamError);
}

// Closed forms of the orientation error: the X–Y–x sequence's second solution
// (Θ + 180°, −Ψ, Φ + 180°) is the same frame (error 0 although Θ and Φ each differ by 180°);
// Φ off by 10° is a turn of 10° about the segment's x axis (error 10°); a missing angle
// gives no sample.
TEST(ReportOrientation, SecondSolutionIsTheSameFrameAndAnOffsetIsItsAngle) {
  auto s = std::make_shared<kinelab::SeriesSet>();
  s->fps = 100;
  s->series = {{"seg_theta", "deg", ""}, {"seg_psi", "deg", ""}, {"seg_phi", "deg", ""}};
  s->values.resize(3, 3);
  s->values.row(0) << 30.0 + 180.0, -120.0, -40.0 + 180.0;  // the second solution of (30, 120, -40)
  s->values.row(1) << 30.0, 120.0, -40.0 + 10.0;
  s->values.row(2) << 30.0, std::nan(""), -40.0;
  const SeriesLookup lookup({s});
  const EulerTriple mine{lookup.find("seg_theta", "t"), lookup.find("seg_psi", "t"), lookup.find("seg_phi", "t")};
  const auto truth = kinelab::io::parse_csv(
      "time_s,seg_theta,seg_psi,seg_phi\n0,30,120,-40\n0.01,30,120,-40\n0.02,30,120,-40\n", "truth.csv");
  const std::size_t columns[3] = {1, 2, 3};
  const auto e = orientation_errors_deg(mine, truth, 0, columns);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NEAR(e[0], 0.0, 1e-6);  // acos near 1 loses half the digits: 1e-6° is still exact enough
  EXPECT_NEAR(e[1], 10.0, 1e-9);
}

TEST(ReportFigures, PngsAndSvgsWithoutATwinInTheOrderWritten) {
  const std::vector<kinelab::RunArtifact> written{{"/o/a.png", "a.png", "fa", "A"}, {"/o/a.svg", "a.svg", "fa", "A"},
                                                  {"/o/b.svg", "b.svg", "fb", "B"}, {"/o/x.csv", "x.csv", "e", "X"},
                                                  {"/o/c.png", "c.png", "fc", "C"}};
  const auto all = select_figures(written, {});
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].name, "a.png");
  EXPECT_EQ(all[1].name, "b.svg");
  EXPECT_EQ(all[2].name, "c.png");
  const auto chosen = select_figures(written, {"c.png", "a.svg"});
  ASSERT_EQ(chosen.size(), 2u);
  EXPECT_EQ(chosen[0].stage, "fc");
  try {
    select_figures(written, {"d.png"});
    FAIL();
  } catch (const kinelab::DataError& e) {
    EXPECT_NE(std::string(e.what()).find("figures: no stage that ran before this one wrote 'd.png'"), std::string::npos);
  }
}

}  // namespace
