// render.stick through the testing kit on a synthetic walker: the PNG's size, both sides'
// colours, nothing outside the pane when zoomed tight, the sampled frame count, progress and
// stop, SVG as vector elements, and the refusals. Needs an X server (scripts/test and the
// ctest line in the brief run under xvfb-run).
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "../../plugins/render/common/canvas_layout.hpp"
#include "stick_test_support.hpp"
#include "support/stock_plugin.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::testing::ParamValues;
using kinelab::testing::TestContext;
using kinelab::Value;
namespace st = stick_test;

constexpr const char* blue = "#1f77b4";  // left side
constexpr const char* red = "#d62728";   // right side

class RenderStick : public ::testing::Test {
 protected:
  RenderStick() : plugin_(kinelab::test::stock_plugin("render_stick")), model_(st::walker_model()) {}

  kinelab::testing::StageResult run(const ParamValues& params, TestContext& ctx,
                                    std::shared_ptr<const kinelab::EventList> events = nullptr) {
    ctx.set_model(&model_);
    kinelab::testing::PortData inputs{{"points", std::make_shared<const kinelab::Points3D>(points_)}};
    if (events) inputs.emplace_back("events", events);
    return plugin_.run(params, inputs, ctx);
  }
  std::string create_error(const ParamValues& params) {
    try {
      plugin_.create(params, &model_);
    } catch (const kinelab::ParamError& e) {
      return e.param() + ": " + e.what();
    }
    return "(accepted)";
  }
  std::string run_error(const ParamValues& params, std::shared_ptr<const kinelab::EventList> events = nullptr) {
    TestContext ctx(dir_.path());
    try {
      run(params, ctx, std::move(events));
    } catch (const kinelab::DataError& e) {
      return e.what();
    }
    return "(ran)";
  }

  kinelab::testing::PluginUnderTest plugin_;
  kinelab::BodyModel model_;
  kinelab::Points3D points_ = st::walker_points(200, 100.0);  // 0 .. 1.99 s
  kinelab::test::TempDir dir_;
};

Value size(int w, int h) { return Value(Value::List{Value(w), Value(h)}); }

TEST_F(RenderStick, WritesAPngOfTheRequestedSizeWithBothSidesColours) {
  TestContext ctx(dir_.path());
  const auto r = run({{"size", size(800, 450)}, {"file", "walk.png"}}, ctx);
  ASSERT_EQ(r.artifacts.size(), 1u);
  EXPECT_EQ(r.artifacts[0].name, "walk.png");
  const st::Image image = st::read_png(dir_ / "walk.png");
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 450);
  const auto l = kinelab_draw::canvas_layout(800, 450);
  const int pane_right = l.width_px - l.right, pane_bottom = l.height_px - l.bottom;
  // Inside the pane: many pixels of each side's colour (the lines are ~1.2 px wide at this
  // scale, dozens of segments each).
  EXPECT_GT(st::count(image, blue, l.left, l.top, pane_right, pane_bottom), 200);
  EXPECT_GT(st::count(image, red, l.left, l.top, pane_right, pane_bottom), 200);
  // Not blank: the background is white, but not everywhere.
  EXPECT_LT(st::count(image, "#ffffff", 0, 0, 800, 450), 800 * 450 * 98 / 100);
}

// floor((to - from) / interval) + 1 frames, said in the artifact's description and the log;
// one progress call per frame, the last at 1.
TEST_F(RenderStick, DrawsFloorOfWindowOverIntervalPlusOneFrames) {
  struct Case { double from, to, interval; int frames; };
  for (const Case c : {Case{0.1, 0.9, 1.0 / 12, 10}, Case{0.0, 1.0, 0.25, 5}, Case{0.5, 0.5, 0.1, 1},
                       Case{0.0, 1.99, 1.0 / 12, 24}}) {
    ASSERT_EQ(static_cast<int>(std::floor((c.to - c.from) / c.interval + 1e-9)) + 1, c.frames);
    TestContext ctx(dir_.path());
    const auto r = run({{"from", c.from}, {"to", c.to}, {"interval_s", c.interval}, {"size", size(400, 300)}}, ctx);
    const std::string said = std::to_string(c.frames) + " frames,";
    ASSERT_EQ(r.artifacts.size(), 1u);
    EXPECT_NE(r.artifacts[0].description.find(said), std::string::npos) << r.artifacts[0].description;
    EXPECT_TRUE(r.logged(kinelab::LogLevel::info, "drew " + said));
    ASSERT_EQ(r.progress.size(), static_cast<std::size_t>(c.frames));
    EXPECT_DOUBLE_EQ(r.progress.back().fraction, 1.0);
  }
  // The whole trial by default: 0 .. 1.99 s.
  TestContext ctx(dir_.path());
  const auto r = run({{"size", size(400, 300)}}, ctx);
  EXPECT_NE(r.artifacts.at(0).description.find("24 frames,"), std::string::npos) << r.artifacts[0].description;
}

// Zoomed tight on one knee with a path through it: lines cross every edge of the pane and
// are clipped there. No stick colour appears in the margins left, above and below the pane
// (the legend's samples are right of it), and a ring 3..5 px outside the frame is white.
TEST_F(RenderStick, NothingIsDrawnOutsideThePaneWhenZoomedTight) {
  TestContext ctx(dir_.path());
  run({{"plane", "sagittal"}, {"zoom_centre", Value(Value::List{Value(0.5), Value(0.55), Value(0.1)})},
       {"zoom_width_m", 0.25}, {"trajectory", Value(Value::List{Value("right_knee"), Value("left_ankle")})},
       {"size", size(800, 450)}},
      ctx);
  const st::Image image = st::read_png(dir_ / "stick.png");
  const auto l = kinelab_draw::canvas_layout(800, 450);
  const int x0 = l.left, y0 = l.top, x1 = l.width_px - l.right, y1 = l.height_px - l.bottom;
  ASSERT_GT(st::count(image, blue, x0, y0, x1, y1) + st::count(image, red, x0, y0, x1, y1), 100) << "nothing drawn";
  for (const char* colour : {blue, red, "#2ca02c", "#9467bd"}) {
    EXPECT_EQ(st::count(image, colour, 0, 0, x0 - 2, 450), 0) << colour << " left of the pane";
    EXPECT_EQ(st::count(image, colour, 0, 0, 800, y0 - 2), 0) << colour << " above the pane";
    EXPECT_EQ(st::count(image, colour, 0, y1 + 2, 800, 450), 0) << colour << " below the pane";
  }
  int not_white = 0;
  for (int d = 3; d <= 5; ++d) {
    for (int x = x0 - d; x <= x1 + d; ++x)
      for (const int y : {y0 - d, y1 + d}) not_white += st::near(image.at(x, y), "#ffffff", 8) ? 0 : 1;
    for (int y = y0 - d; y <= y1 + d; ++y)
      for (const int x : {x0 - d, x1 + d}) not_white += st::near(image.at(x, y), "#ffffff", 8) ? 0 : 1;
  }
  EXPECT_EQ(not_white, 0) << "pixels drawn just outside the pane";
}

// The figure lands where the projection says: zoomed on the left knee at 0.25 s (legs apart,
// the right knee 0.3 m ahead), the pane's centre pixel is the left side's blue, within 2 px.
TEST_F(RenderStick, TheLandmarkLandsAtItsProjectedPixel) {
  const Eigen::Index f = 25;  // 0.25 s at 100 Hz
  const Eigen::Vector3d knee = points_.at(f, *points_.landmark_index("left_knee"));
  TestContext ctx(dir_.path());
  run({{"plane", "sagittal"}, {"from", 0.25}, {"to", 0.25}, {"zoom_width_m", 1.0}, {"size", size(800, 450)},
       {"zoom_centre", Value(Value::List{Value(knee.x()), Value(knee.y()), Value(knee.z())})}},
      ctx);
  const st::Image image = st::read_png(dir_ / "stick.png");
  const auto l = kinelab_draw::canvas_layout(800, 450);
  const int cx = l.left + l.pane().width_px / 2, cy = l.top + l.pane().height_px / 2;
  EXPECT_GT(st::count(image, blue, cx - 2, cy - 2, cx + 3, cy + 3), 0) << "no left-side line at the knee's pixel";
  EXPECT_EQ(st::count(image, red, cx - 2, cy - 2, cx + 3, cy + 3), 0);
  // The right knee, 0.3 m ahead at 1 m across 800 - margins px: red there.
  const int rx = cx + static_cast<int>(std::lround(0.3 * l.pane().width_px / 1.0));
  EXPECT_GT(st::count(image, red, rx - 2, cy - 2, rx + 3, cy + 3), 0) << "no right-side line at the right knee's pixel";
}

TEST_F(RenderStick, FromAndToAsEventsWithOffsets) {
  auto events = std::make_shared<kinelab::EventList>();
  events->events = {{"touchdown", 0.4, ""}, {"takeoff", 1.0, ""}};
  TestContext ctx(dir_.path());
  const auto r = run({{"from", "takeoff-0.2"}, {"to", "takeoff+0.2"}, {"interval_s", 0.05}, {"size", size(400, 300)}},
                     ctx, events);
  EXPECT_NE(r.artifacts.at(0).description.find("9 frames,"), std::string::npos) << r.artifacts[0].description;
  const std::string unknown = run_error({{"from", "takeof"}}, events);
  EXPECT_NE(unknown.find("from: no event 'takeof' (did you mean 'takeoff'?); the events input has: touchdown, takeoff"),
            std::string::npos) << unknown;
  EXPECT_NE(run_error({{"from", "takeoff"}}).find("no events input is connected"), std::string::npos);
  EXPECT_NE(run_error({{"from", 5.0}, {"to", 6.0}}).find("outside the trial"), std::string::npos);
}

// The SDK's event times (kinelab/math/event_reference.hpp): #k counts in the list's (time)
// order, before/after chains, an offset on either. Two takeoffs: 0.5 and 1.0 s.
TEST_F(RenderStick, FromAndToAsEventReferences) {
  auto events = std::make_shared<kinelab::EventList>();
  events->events = {{"takeoff", 0.5, ""}, {"touchdown", 0.8, ""}, {"takeoff", 1.0, ""}};
  TestContext ctx(dir_.path());
  // touchdown before takeoff#2 is 0.8 s; 0.8 - 0.2 ... takeoff#2 + 0.2 = 0.6 .. 1.2 s every 0.05 s: 13 frames.
  const auto r = run({{"from", "touchdown before takeoff#2-0.2"}, {"to", "takeoff#2+0.2"}, {"interval_s", 0.05},
                      {"size", size(400, 300)}},
                     ctx, events);
  EXPECT_NE(r.artifacts.at(0).description.find("13 frames,"), std::string::npos) << r.artifacts[0].description;
  // A known name that the reference does not find: no suggestion, the names there are.
  const std::string missing = run_error({{"from", "takeoff#3"}}, events);
  EXPECT_NE(missing.find("from: no event 'takeoff#3'; the events input has: takeoff, touchdown"), std::string::npos)
      << missing;
}

TEST_F(RenderStick, RefusesBadParamsWithClearMessages) {
  EXPECT_EQ(create_error({{"follow", "left_hipp"}, {"zoom_width_m", 1.0}}),
            "follow: landmark 'left_hipp' is not in body model 'walker' (did you mean 'left_hip'?)");
  EXPECT_EQ(create_error({{"trajectory", Value(Value::List{Value("rigth_knee")})}}),
            "trajectory: landmark 'rigth_knee' is not in body model 'walker' (did you mean 'right_knee'?)");
  EXPECT_EQ(create_error({{"from", 1.0}, {"to", 0.5}}), "from: from (1 s) is after to (0.5 s)");
  EXPECT_EQ(create_error({{"from", "takeoff+0.1"}, {"to", "takeoff-0.1"}}),
            "from: from (takeoff+0.1 s) is after to (takeoff-0.1 s)");
  EXPECT_EQ(create_error({{"follow", "left_hip"}}), "follow: a zoom needs zoom_width_m (the visible width in m)");
  EXPECT_EQ(create_error({{"zoom_centre", Value(Value::List{Value(1.0), Value(2.0)})}, {"zoom_width_m", 1.0}}),
            "zoom_centre: expected 3 numbers [X, Y, Z] in metres, got 2");
  EXPECT_EQ(create_error({{"follow", "left_hip"}, {"zoom_width_m", 1.0},
                          {"zoom_centre", Value(Value::List{Value(1.0), Value(2.0), Value(3.0)})}}),
            "follow: give either follow or zoom_centre, not both");
  EXPECT_EQ(create_error({{"file", "stick.jpg"}}), "file: the picture is a PNG: the name must end in .png, got 'stick.jpg'");
  EXPECT_EQ(create_error({{"size", size(800, 450)}}), "(accepted)");
  // The declaration's own checks (the host's messages): range and choice.
  EXPECT_NE(create_error({{"theta_deg", 120.0}}).find("out of range"), std::string::npos);
  EXPECT_NE(create_error({{"plane", "coronal"}}).find("plane"), std::string::npos);
}

TEST_F(RenderStick, StopsBetweenFramesWhenAsked) {
  TestContext ctx(dir_.path());
  ctx.on_progress([&](double, std::string_view) { ctx.request_stop(); });
  try {
    run({{"size", size(400, 300)}}, ctx);
    FAIL() << "the stage did not stop";
  } catch (const kinelab::Error& e) {
    EXPECT_NE(std::string(e.what()).find("stopped on request after frame 1 of 24"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(ctx.artifacts().empty());
  EXPECT_EQ(ctx.progress_calls().size(), 1u);
}

// SVG: the stick lines and the text are SVG elements, not an embedded raster.
TEST_F(RenderStick, SvgHoldsLinesAndTextAsVectors) {
  TestContext ctx(dir_.path());
  const auto r = run({{"svg", true}, {"size", size(800, 450)}, {"file", "v.png"}}, ctx);
  ASSERT_EQ(r.artifacts.size(), 2u);
  EXPECT_EQ(r.artifacts[1].name, "v.svg");
  const std::string svg = kinelab::test::read_file(dir_ / "v.svg");
  std::size_t lines = 0;
  for (auto p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) ++lines;
  // 24 frames x 7 links, all inside the fitted pane, plus frame, ticks and legend: 168+
  // segments, which gl2ps joins into one polyline where they connect (a leg's two links);
  // 163 here. A raster export would give none.
  EXPECT_GE(lines, 24u * 4u);
  EXPECT_NE(svg.find("<text"), std::string::npos);
  EXPECT_NE(svg.find(">left side<"), std::string::npos);
  EXPECT_EQ(svg.find("<image"), std::string::npos);
}

// PDF beside the SVG (both asked): the same vector content, as PDF path and text operators
// (the four-pane test also checks the PDF's one image is the blank 3D layer).
TEST_F(RenderStick, PdfBesideTheSvgHoldsTheSameLinesAsOperators) {
  TestContext ctx(dir_.path());
  const auto r = run({{"svg", true}, {"pdf", true}, {"size", size(800, 450)}, {"file", "v.png"}}, ctx);
  ASSERT_EQ(r.artifacts.size(), 3u);
  EXPECT_EQ(r.artifacts[1].name, "v.svg");
  EXPECT_EQ(r.artifacts[2].name, "v.pdf");
  const std::string pdf = kinelab::test::read_file(dir_ / "v.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  std::size_t line_tos = 0;
  for (auto p = pdf.find(" l\n"); p != std::string::npos; p = pdf.find(" l\n", p + 1)) ++line_tos;
  EXPECT_GE(line_tos, 24u * 7u);  // every link of the 24 frames is a line-to of its own
  EXPECT_NE(pdf.find("(left side) Tj"), std::string::npos);
}

}  // namespace
