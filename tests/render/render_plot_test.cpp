// render.plot through the testing kit: the PNG's size, the plotted line's colour, a second
// series in its own colour, NaN gaps drawn without error, event markers, SVG as vectors, an
// unknown series refused at validate time (describe(), with did-you-mean) and at run time,
// and the bad parameters. Needs an X server (xvfb-run).
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <kinelab/description.hpp>

#include "stick_test_support.hpp"
#include "support/stock_plugin.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::testing::ParamValues;
using kinelab::testing::TestContext;
using kinelab::Value;
namespace st = stick_test;

constexpr const char* blue = "#1f77b4";  // the first series
constexpr const char* red = "#d62728";   // the second

Value list(std::initializer_list<const char*> names) {
  Value::List l;
  for (const char* n : names) l.emplace_back(n);
  return Value(l);
}
Value size(int w, int h) { return Value(Value::List{Value(w), Value(h)}); }

// 1 s at 100 Hz of knee_angle (deg) = 140 + 30 sin(2πt) and hip_angle (deg) = 90 + 20 t.
std::shared_ptr<kinelab::SeriesSet> angles() {
  auto s = std::make_shared<kinelab::SeriesSet>();
  s->fps = 100;
  s->series = {{"knee_angle", "deg", "knee"}, {"hip_angle", "deg", "hip"}};
  s->values.resize(100, 2);
  for (int f = 0; f < 100; ++f) {
    s->values(f, 0) = 140 + 30 * std::sin(2 * M_PI * f / 100.0);
    s->values(f, 1) = 90 + 20 * f / 100.0;
  }
  return s;
}

class RenderPlot : public ::testing::Test {
 protected:
  RenderPlot() : plugin_(kinelab::test::stock_plugin("render_plot")) {}

  kinelab::testing::StageResult run(const ParamValues& params, std::shared_ptr<const kinelab::SeriesSet> series,
                                    std::shared_ptr<const kinelab::EventList> events = nullptr) {
    TestContext ctx(dir_.path());
    kinelab::testing::PortData inputs{{"series", std::move(series)}};
    if (events) inputs.emplace_back("events", events);
    return plugin_.run(params, inputs, ctx);
  }
  std::string error(const ParamValues& params, std::shared_ptr<const kinelab::SeriesSet> series = angles(),
                    std::shared_ptr<const kinelab::EventList> events = nullptr) {
    try {
      run(params, std::move(series), std::move(events));
    } catch (const kinelab::ParamError& e) {
      return e.param() + ": " + e.what();
    } catch (const kinelab::Error& e) {
      return e.what();
    }
    return "(ran)";
  }

  kinelab::testing::PluginUnderTest plugin_;
  kinelab::test::TempDir dir_;
};

TEST_F(RenderPlot, WritesAPngOfTheRequestedSizeWithTheLineInItsColour) {
  const auto r = run({{"series", list({"knee_angle"})}, {"size", size(900, 500)}, {"file", "k.png"}}, angles());
  ASSERT_EQ(r.artifacts.size(), 1u);
  EXPECT_EQ(r.artifacts[0].name, "k.png");
  const st::Image image = st::read_png(dir_ / "k.png");
  EXPECT_EQ(image.width, 900);
  EXPECT_EQ(image.height, 500);
  EXPECT_GT(st::count(image, blue, 0, 0, 900, 500), 800) << "the knee angle's line is missing";
  EXPECT_EQ(st::count(image, red, 0, 0, 900, 500), 0) << "a second colour without a second series";
}

TEST_F(RenderPlot, SeveralSeriesInTheirOwnColours) {
  run({{"series", list({"knee_angle", "hip_angle"})}, {"size", size(900, 500)}}, angles());
  const st::Image image = st::read_png(dir_ / "plot.png");
  EXPECT_GT(st::count(image, blue, 0, 0, 900, 500), 800);
  EXPECT_GT(st::count(image, red, 0, 0, 900, 500), 400);
}

TEST_F(RenderPlot, ASeriesWithNanGapsDrawsWithoutError) {
  auto s = angles();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int f = 0; f < 10; ++f) s->values(f, 0) = nan;    // a leading gap
  for (int f = 40; f < 55; ++f) s->values(f, 0) = nan;   // one inside
  s->values(70, 0) = nan;                                 // a single sample
  const auto r = run({{"series", list({"knee_angle"})}, {"size", size(900, 500)}}, s);
  ASSERT_EQ(r.artifacts.size(), 1u);
  EXPECT_NE(r.artifacts[0].description.find("2 gaps"), std::string::npos) << r.artifacts[0].description;
  const st::Image image = st::read_png(dir_ / "plot.png");
  EXPECT_GT(st::count(image, blue, 0, 0, 900, 500), 600);
  // All NaN in the window: nothing to plot, said clearly.
  for (int f = 0; f < 100; ++f) s->values(f, 0) = nan;
  EXPECT_NE(error({{"series", list({"knee_angle"})}}, s).find("no finite value in the window"), std::string::npos);
}

TEST_F(RenderPlot, EventsAsMarkersAndWindowBounds) {
  auto events = std::make_shared<kinelab::EventList>();
  events->events = {{"touchdown", 0.2, ""}, {"takeoff", 0.5, ""}, {"touchdown", 0.9, ""}};
  const auto r = run({{"series", list({"knee_angle"})}, {"from", "takeoff-0.1"}, {"to", 0.95}}, angles(), events);
  EXPECT_NE(r.artifacts.at(0).description.find("knee_angle, 0.4..0.95 s, 2 event markers"), std::string::npos)
      << r.artifacts[0].description;
  const auto only = run({{"series", list({"knee_angle"})}, {"events", list({"takeoff"})}}, angles(), events);
  EXPECT_NE(only.artifacts.at(0).description.find("1 event markers"), std::string::npos);
  EXPECT_EQ(error({{"series", list({"knee_angle"})}, {"events", list({"takeof"})}}, angles(), events),
            "events: no event 'takeof' (did you mean 'takeoff'?) in the events input");
  EXPECT_NE(error({{"series", list({"knee_angle"})}, {"from", "takeoff"}}).find("no events input is connected"),
            std::string::npos);
}

TEST_F(RenderPlot, SvgIsVector) {
  const auto r = run({{"series", list({"knee_angle"})}, {"svg", true}}, angles());
  ASSERT_EQ(r.artifacts.size(), 2u);
  const std::string svg = kinelab::test::read_file(dir_ / "plot.svg");
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find(">time (s)<"), std::string::npos);
  EXPECT_NE(svg.find(">knee_angle (deg)<"), std::string::npos);
  EXPECT_EQ(svg.find("<image"), std::string::npos) << "an embedded raster in the SVG";
}

TEST_F(RenderPlot, PdfIsVector) {
  const auto r = run({{"series", list({"knee_angle"})}, {"pdf", true}}, angles());
  ASSERT_EQ(r.artifacts.size(), 2u);
  EXPECT_EQ(r.artifacts[1].name, "plot.pdf");
  const std::string pdf = kinelab::test::read_file(dir_ / "plot.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  std::size_t line_tos = 0;
  for (auto p = pdf.find(" l\n"); p != std::string::npos; p = pdf.find(" l\n", p + 1)) ++line_tos;
  EXPECT_GE(line_tos, 50u);  // the curve's samples and the axes as path operators
  EXPECT_NE(pdf.find("Tj"), std::string::npos);  // axis titles and ticks as text
}

TEST_F(RenderPlot, AnUnknownSeriesIsRefusedAtValidateAndAtRun) {
  const auto stage = plugin_.create({{"series", list({"knee_angel"})}});
  kinelab::InputDescriptions inputs;
  inputs.add("series", kinelab::DataDescription::series_set(angles()->series));
  try {
    stage->describe(inputs);
    ADD_FAILURE() << "an unknown series passed validation";
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(e.param(), "series");
    EXPECT_NE(std::string(e.what()).find("did you mean 'knee_angle'?"), std::string::npos) << e.what();
  }
  const auto ok = plugin_.create({{"series", list({"knee_angle"})}});
  EXPECT_NO_THROW(ok->describe(inputs));
  EXPECT_EQ(error({{"series", list({"knee_angel"})}}),
            "series: no series 'knee_angel' (did you mean 'knee_angle'?) in the series input");
}

TEST_F(RenderPlot, RefusesBadParams) {
  EXPECT_NE(error({}).find("series"), std::string::npos) << error({});
  EXPECT_EQ(error({{"series", Value(Value::List{})}}), "series: name at least one series to plot");
  EXPECT_EQ(error({{"series", list({"knee_angle"})}, {"y_range", Value(Value::List{Value(180), Value(90)})}}),
            "y_range: expected [low, high] with low < high, e.g. [90, 180]");
  EXPECT_EQ(error({{"series", list({"knee_angle"})}, {"from", 0.8}, {"to", 0.2}}),
            "from: from (0.8 s) must be before to (0.2 s)");
  EXPECT_EQ(error({{"series", list({"knee_angle"})}, {"file", "p.svg"}}),
            "file: the picture is a PNG: the name must end in .png, got 'p.svg'");
}

}  // namespace
