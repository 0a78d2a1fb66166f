// render.four_pane through the testing kit on the synthetic walker: the PNG's size, every
// pane drawn in both sides' colours, nothing across the pane borders (the separator column
// and row are background), the free view unlike the planes and the only pane phi_deg moves,
// `at` as an event, SVG as vectors, and the refusals. Needs an X server (xvfb-run).
#include <memory>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "../../plugins/render/four_pane/four_pane_layout.hpp"
#include "stick_test_support.hpp"
#include "support/stock_plugin.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::testing::ParamValues;
using kinelab::testing::TestContext;
using kinelab::Value;
namespace st = stick_test;
namespace fp = kinelab_four_pane;

constexpr const char* blue = "#1f77b4";  // left side
constexpr const char* red = "#d62728";   // right side
constexpr int W = 1000, H = 800;

Value size(int w, int h) { return Value(Value::List{Value(w), Value(h)}); }

class RenderFourPane : public ::testing::Test {
 protected:
  RenderFourPane() : plugin_(kinelab::test::stock_plugin("render_four_pane")), model_(st::walker_model()) {}

  st::Image draw(ParamValues params, const std::string& file = "fp.png") {
    TestContext ctx(dir_.path());
    params["size"] = size(W, H);
    params["file"] = Value(file);
    run(params, ctx);
    return st::read_png(dir_ / file);
  }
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
    } catch (const kinelab::Error& e) {
      return e.what();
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
  static std::shared_ptr<const kinelab::EventList> events() {
    auto e = std::make_shared<kinelab::EventList>();
    e->events = {{"touchdown", 0.3, ""}, {"takeoff", 0.8, ""}};
    return e;
  }

  kinelab::testing::PluginUnderTest plugin_;
  kinelab::BodyModel model_;
  kinelab::Points3D points_ = st::walker_points(200, 100.0);  // 0 .. 1.99 s
  kinelab::test::TempDir dir_;
};

// Pixels of pane k that are not white.
int ink(const st::Image& image, const fp::PixelRect& r) {
  return r.width * r.height - st::count(image, "#ffffff", r.x, r.y, r.x + r.width, r.y + r.height);
}

// Pixels at which two panes' contents differ (each pane against its own origin).
int differing(const st::Image& image, const fp::PixelRect& a, const st::Image& other, const fp::PixelRect& b) {
  int n = 0;
  for (int y = 0; y < std::min(a.height, b.height); ++y)
    for (int x = 0; x < std::min(a.width, b.width); ++x) {
      const auto& p = image.at(a.x + x, a.y + y);
      const auto& q = other.at(b.x + x, b.y + y);
      n += (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 60) ? 1 : 0;
    }
  return n;
}

TEST_F(RenderFourPane, EveryPaneIsDrawnInBothSidesColours) {
  const st::Image image = draw({{"at", 1.15}});
  EXPECT_EQ(image.width, W);
  EXPECT_EQ(image.height, H);
  const auto l = fp::four_pane_layout(W, H);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& r = l.panes[k];
    EXPECT_GT(st::count(image, blue, r.x, r.y, r.x + r.width, r.y + r.height), 30) << "pane " << k;
    EXPECT_GT(st::count(image, red, r.x, r.y, r.x + r.width, r.y + r.height), 30) << "pane " << k;
    EXPECT_GT(ink(image, r), 500) << "pane " << k << " is blank";
  }
}

TEST_F(RenderFourPane, NothingCrossesThePaneBorders) {
  // A width far smaller than the figure: every pane's lines run off its edges and must be clipped.
  for (const double width_m : {0.3, 3.0}) {
    const st::Image image = draw({{"at", 1.0}, {"width_m", width_m}});
    const auto l = fp::four_pane_layout(W, H);
    const int grid_top = l.title_band, grid_bottom = H - l.legend_band;
    // The separator column between the left and right cells, over the grid, and the row
    // between the top and bottom cells, over the whole width: background only.
    EXPECT_EQ(ink(image, {l.separator_x - 3, grid_top, 6, grid_bottom - grid_top}), 0) << "width_m " << width_m;
    EXPECT_EQ(ink(image, {0, l.separator_y - 3, W, 6}), 0) << "width_m " << width_m;
    // Side colours only inside the panes (the legend band excluded).
    for (const char* colour : {blue, red}) {
      int inside = 0;
      for (const auto& r : l.panes) inside += st::count(image, colour, r.x - 2, r.y - 2, r.x + r.width + 2, r.y + r.height + 2);
      EXPECT_EQ(st::count(image, colour, 0, 0, W, grid_bottom), inside) << colour << " outside a pane, width_m " << width_m;
    }
  }
}

TEST_F(RenderFourPane, TheFreeViewDiffersFromThePlanesAndOnlyItFollowsPhi) {
  const st::Image a = draw({{"at", 1.0}, {"phi_deg", 45.0}, {"theta_deg", -45.0}}, "a.png");
  const st::Image b = draw({{"at", 1.0}, {"phi_deg", -30.0}, {"theta_deg", -45.0}}, "b.png");
  const auto l = fp::four_pane_layout(W, H);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_GT(differing(a, l.panes[3], a, l.panes[k]), 200) << "free view like plane pane " << k;
    EXPECT_EQ(differing(a, l.panes[k], b, l.panes[k]), 0) << "phi_deg moved plane pane " << k;
  }
  EXPECT_GT(differing(a, l.panes[3], b, l.panes[3]), 200) << "phi_deg did not move the free view";
}

TEST_F(RenderFourPane, AtAnEventWithAnOffset) {
  TestContext ctx(dir_.path());
  const auto r = run({{"at", "takeoff+0.05"}, {"size", size(W, H)}}, ctx, events());
  ASSERT_EQ(r.artifacts.size(), 1u);
  EXPECT_EQ(r.artifacts[0].name, "four_pane.png");
  EXPECT_NE(r.artifacts[0].description.find("t = 0.85 s (frame 85, takeoff+0.05 s)"), std::string::npos)
      << r.artifacts[0].description;
  const std::string unknown = run_error({{"at", "takeof"}}, events());
  EXPECT_NE(unknown.find("at: no event 'takeof' (did you mean 'takeoff'?)"), std::string::npos) << unknown;
  EXPECT_NE(run_error({{"at", "takeoff"}}).find("no events input is connected"), std::string::npos);
  EXPECT_NE(run_error({{"at", 5.0}}).find("at: 5 s = 5 s is outside the trial (0..1.99 s)"), std::string::npos)
      << run_error({{"at", 5.0}});
}

TEST_F(RenderFourPane, SvgHoldsLinesAndTextAsVectors) {
  TestContext ctx(dir_.path());
  const auto r = run({{"at", 1.0}, {"svg", true}, {"file", "v.png"}, {"size", size(W, H)}}, ctx);
  ASSERT_EQ(r.artifacts.size(), 2u);
  EXPECT_EQ(r.artifacts[1].name, "v.svg");
  const std::string svg = kinelab::test::read_file(dir_ / "v.svg");
  std::size_t lines = 0;
  for (auto p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) ++lines;
  EXPECT_GE(lines, 4u * 7u);  // at least the walker's 7 links in each pane
  EXPECT_NE(svg.find(">Sagittal plane (X–Y), seen from the right<"), std::string::npos);
  EXPECT_NE(svg.find(">left side<"), std::string::npos);
  EXPECT_EQ(svg.find("<image"), std::string::npos) << "an embedded raster in the SVG";
}

// PDF (pdf: true) through the same gl2ps export as the SVG: lines as path operators, text as
// text (gl2ps writes the page uncompressed, so the legend's words are in it). VTK's OpenGL2
// exporter also puts the window's 3D layer under them as one image; these pictures have no
// 3D props, so that image must be blank: every byte white.
TEST_F(RenderFourPane, PdfHoldsLinesAndTextAsVectors) {
  TestContext ctx(dir_.path());
  const auto r = run({{"at", 1.0}, {"pdf", true}, {"file", "v.png"}, {"size", size(W, H)}}, ctx);
  ASSERT_EQ(r.artifacts.size(), 2u);
  EXPECT_EQ(r.artifacts[1].name, "v.pdf");
  const std::string pdf = kinelab::test::read_file(dir_ / "v.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
  std::size_t strokes = 0;
  for (auto p = pdf.find(" l\n"); p != std::string::npos; p = pdf.find(" l\n", p + 1)) ++strokes;
  EXPECT_GE(strokes, 4u * 7u);  // line-to operators: at least the walker's 7 links in each pane
  EXPECT_NE(pdf.find("(left side) Tj"), std::string::npos);
  std::size_t images = 0;
  for (auto p = pdf.find("/Subtype /Image"); p != std::string::npos; p = pdf.find("/Subtype /Image", p + 1)) {
    ++images;
    const auto start = pdf.find("stream\n", p) + 7;
    const auto end = pdf.find("endstream", start);
    ASSERT_NE(end, std::string::npos);
    const std::string_view pixels(pdf.data() + start, end - start);
    EXPECT_GE(pixels.size(), static_cast<std::size_t>(W) * H * 3);
    EXPECT_EQ(pixels.substr(0, static_cast<std::size_t>(W) * H * 3).find_first_not_of('\xff'), std::string_view::npos)
        << "the PDF's image holds more than the blank 3D layer";
  }
  EXPECT_LE(images, 1u);
}

TEST_F(RenderFourPane, RefusesBadParams) {
  EXPECT_NE(create_error({}).find("at"), std::string::npos) << create_error({});
  EXPECT_EQ(create_error({{"at", 1.15}}), "(accepted)");
  EXPECT_EQ(create_error({{"at", Value(Value::List{})}}),
            "at: expected a time in seconds (e.g. 0.5) or an event (e.g. takeoff, takeoff-0.2, takeoff#2, touchdown "
            "before takeoff)");
  // Event times of the SDK's grammar: a malformed reference and a label are refused when the
  // stage is made (validation), naming the parameter.
  EXPECT_NE(create_error({{"at", "takeoff#0"}}).find("at: event reference 'takeoff#0'"), std::string::npos)
      << create_error({{"at", "takeoff#0"}});
  EXPECT_NE(create_error({{"at", "right:takeoff"}}).find("take no label ('right:'); give the event, e.g. takeoff"),
            std::string::npos)
      << create_error({{"at", "right:takeoff"}});
  EXPECT_EQ(create_error({{"at", "touchdown before takeoff+0.05"}}), "(accepted)");
  EXPECT_EQ(create_error({{"at", 1.0}, {"file", "fp.jpg"}}),
            "file: the picture is a PNG: the name must end in .png, got 'fp.jpg'");
  EXPECT_EQ(create_error({{"at", 1.0}, {"size", Value(Value::List{Value(800)})}}),
            "size: expected [width, height] in whole pixels, e.g. [1600, 900]");
  EXPECT_NE(create_error({{"at", 1.0}, {"theta_deg", 120.0}}).find("out of range"), std::string::npos);
  EXPECT_NE(create_error({{"at", 1.0}, {"width_m", -1.0}}).find("out of range"), std::string::npos);
  kinelab::BodyModel no_links = model_;
  no_links.links.clear();
  try {
    plugin_.create({{"at", 1.15}}, &no_links);
    ADD_FAILURE() << "a model without links was accepted";
  } catch (const kinelab::Error& e) {
    EXPECT_NE(std::string(e.what()).find("has none (links:)"), std::string::npos) << e.what();
  }
}

}  // namespace
