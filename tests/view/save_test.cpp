// What the viewer saves is what the window shows, drawn by the pipeline's renderers: in four-
// pane mode render.four_pane's picture of the shown frame with the window's views, zooms,
// trajectories and picked links (highlighted), from the window's save and from `--save`; the
// pixels are compared with render.four_pane run by the test with parameters it builds from the
// window's state. The highlight colour is at the picked link's projected midpoint in every
// pane; trajectory pixels are there when the trajectories are on and not when they are off.
// With the free view alone, render.stick's picture has the paths and the highlight.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <QApplication>
#include <QImage>
#include <QTest>

#include <gtest/gtest.h>

#include <kinelab/data.hpp>
#include <kinelab/render/axonometric.hpp>

#include "canvas_layout.hpp"
#include "four_pane_layout.hpp"
#include "main_window.hpp"
#include "plugin_stage.hpp"
#include "run_folder_fixture.hpp"
#include "scene_loader.hpp"
#include "stick_pane.hpp"

namespace {

namespace fs = std::filesystem;
namespace kr = kinelab::render;
using kinelab::Value;
using kinelab_view::MainWindow;
using ViewSave = kinelab_view_test::RunFolderTest;

const char* kThigh[2] = {"left_hip", "left_knee"};
const char* kShank[2] = {"left_knee", "left_ankle"};

Value point(const Eigen::Vector3d& p) { return Value(Value::List{Value(p.x()), Value(p.y()), Value(p.z())}); }

// The pane zooms, views and image size the test gives render.four_pane itself.
struct FourPaneRequest {
  std::array<kr::Zoom, 4> zooms;
  double phi_deg = 0, theta_deg = 0;
  int width_px = 0, height_px = 0;
  bool trajectories = false, highlight = false;
  double width_m() const {  // one scale for the four panes: the widest
    double w = 0;
    for (const auto& z : zooms) w = std::max(w, z.width_m);
    return w;
  }
};

// render.four_pane run through the registry as the host runs it, with parameters written
// here from the request (not by the viewer's picture_params); returns the PNG's path.
fs::path run_four_pane(const kinelab_view::Scene& scene, Eigen::Index frame, const FourPaneRequest& r,
                       const fs::path& out_dir) {
  Value::List centres, trajectory, highlight;
  for (const auto& z : r.zooms) centres.push_back(point(z.centre_m));
  if (r.trajectories)
    for (const auto& l : scene.model->landmarks)
      if (scene.points.landmark_index(l)) trajectory.emplace_back(l);
  if (r.highlight)
    highlight = {Value(Value::List{Value(kThigh[0]), Value(kThigh[1])}),
                 Value(Value::List{Value(kShank[0]), Value(kShank[1])})};
  const kinelab_view::ParamValues params{
      {"at", Value(scene.points.time_s(frame))},
      {"phi_deg", Value(r.phi_deg)},
      {"theta_deg", Value(r.theta_deg)},
      {"zoom_centres", Value(centres)},
      {"width_m", Value(r.width_m())},
      {"trajectory", Value(trajectory)},
      {"highlight", Value(highlight)},
      {"size", Value(Value::List{Value(r.width_px), Value(r.height_px)})},
      {"title", Value(scene.title + " \u2014 frame " + std::to_string(scene.points.first_frame + frame))},
      {"file", Value("expected.png")},
  };
  kinelab::Inputs inputs;
  inputs.add("points", kinelab::Data(std::make_shared<const kinelab::Points3D>(scene.points)));
  if (!scene.events.events.empty())
    inputs.add("events", kinelab::Data(std::make_shared<const kinelab::EventList>(scene.events)));
  fs::create_directories(out_dir);
  kinelab_view::run_plugin("render.four_pane", params, inputs, &*scene.model, out_dir);
  return out_dir / "expected.png";
}

// Pixels of `a` and `b` (same size) that differ by more than `tolerance` levels in a channel.
long differing_pixels(const QImage& a, const QImage& b, int tolerance) {
  long n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      n += std::abs(qRed(p) - qRed(q)) > tolerance || std::abs(qGreen(p) - qGreen(q)) > tolerance ||
           std::abs(qBlue(p) - qBlue(q)) > tolerance;
    }
  return n;
}

bool near_colour(QRgb c, int r, int g, int b, int tolerance) {
  return std::abs(qRed(c) - r) <= tolerance && std::abs(qGreen(c) - g) <= tolerance &&
         std::abs(qBlue(c) - b) <= tolerance;
}

// Pixels in the trajectory colours (body_lines.cpp: #2ca02c, #9467bd, #ff7f0e, #8c564b,
// #e377c2), which no link, grid or text uses.
// A pixel of a path: one of the path colours blended over white at half strength or more
// (the pictures are antialiased, and a path about 1 px wide leaves few pixels of the pure
// colour), each channel within 12 levels of that blend.
bool path_ink(QRgb p, const int (&c)[3]) {
  const int ch[3] = {qRed(p), qGreen(p), qBlue(p)};
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (c[i] < c[k]) k = i;  // the channel the colour darkens most says how much of it there is
  const double share = (255.0 - ch[k]) / (255.0 - c[k]);
  if (share < 0.5 || share > 1.05) return false;
  for (int i = 0; i < 3; ++i)
    if (std::abs(ch[i] - (255.0 - share * (255.0 - c[i]))) > 12.0) return false;
  return true;
}

long trajectory_pixels(const QImage& img) {
  const int colours[5][3] = {
      {0x2c, 0xa0, 0x2c}, {0x94, 0x67, 0xbd}, {0xff, 0x7f, 0x0e}, {0x8c, 0x56, 0x4b}, {0xe3, 0x77, 0xc2}};
  long n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      for (const auto& c : colours) n += path_ink(img.pixel(x, y), c);
  return n;
}

// In every pane where the link is drawn at least 12 px long, the colours around its projected
// midpoint (the same Viewport render.four_pane draws with: the pane's view, its zoom centre,
// the one width, the layout's pane). Returns {panes checked, panes with the highlight there}.
std::pair<int, int> highlight_at_midpoints(const QImage& img, const kinelab_view::Scene& scene, Eigen::Index frame,
                                           const FourPaneRequest& r, const char* const link[2]) {
  const auto layout = kinelab_four_pane::four_pane_layout(img.width(), img.height());
  const kr::View views[4] = {kr::plane_view(kr::Plane::sagittal), kr::plane_view(kr::Plane::frontal),
                             kr::plane_view(kr::Plane::transverse), kr::View::from_degrees(r.phi_deg, r.theta_deg)};
  const auto a = *scene.points.landmark_index(link[0]), b = *scene.points.landmark_index(link[1]);
  int checked = 0, highlighted = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& pane = layout.panes[k];
    const kr::Viewport vp(views[k], {r.zooms[k].centre_m, r.width_m()}, pane.size());
    const auto seg = vp.line(scene.points.at(frame, a), scene.points.at(frame, b));
    if (!seg || (seg->b - seg->a).norm() < 12) continue;
    ++checked;
    const Eigen::Vector2d mid = 0.5 * (seg->a + seg->b);
    const QPoint px(pane.x + static_cast<int>(std::lround(mid.x())),
                    pane.y + static_cast<int>(std::lround(mid.y())));
    // #00c0c0 within 12 levels (12 keeps the nearest other colours out: the left side's
    // #1f77b4 is 31 levels of red away, the path colour #2ca02c 44), on at least 3 pixels
    // within 3 px of the midpoint: the line is 6.5 px wide at 1600 px (4 px in the window's
    // 1100 px picture), and lines drawn over the links (the events' leader lines) may cross
    // the midpoint itself.
    int near = 0;
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) {
        const QPoint q = px + QPoint(dx, dy);
        near += img.valid(q) && near_colour(img.pixel(q), 0x00, 0xc0, 0xc0, 12);
      }
    highlighted += near >= 3;
  }
  return {checked, highlighted};
}

TEST_F(ViewSave, FourPanesSavedAreRenderFourPanesPictureOfTheShownFrameViewsZoomsPathsAndPicks) {
  // The points file with the model: no events, so no event label (drawn over the links with a
  // white veil) covers a midpoint; the command-line test below has the run's events.
  MainWindow w;
  w.open_target(run_dir() / "points3d.csv", kinelab::test::source_dir() / "configs/models/hurdler.yaml");
  w.set_four_panes(true);
  ASSERT_TRUE(kinelab_view_test::show_active(w));
  w.free_pane()->set_orbit({35, 20});
  const Eigen::Index frame = w.scene().points.frames() / 2;
  w.show_frame_of_clock(frame);
  w.pick_by_names(std::string(kThigh[0]) + "-" + kThigh[1] + "," + kShank[0] + "-" + kShank[1]);
  // A rubber band in the sagittal pane: its zoom differs from the others'.
  auto* sagittal = w.pane(0);
  QTest::mousePress(sagittal, Qt::RightButton, Qt::NoModifier, QPoint(sagittal->width() / 5, sagittal->height() / 5));
  QTest::mouseRelease(sagittal, Qt::RightButton, Qt::NoModifier,
                      QPoint(sagittal->width() * 4 / 5, sagittal->height() * 4 / 5));
  QTest::keyClick(&w, Qt::Key_T);  // trajectories on, through the window's shortcut
  QTest::qWait(50);

  FourPaneRequest r;
  for (int k = 0; k < 4; ++k) r.zooms[static_cast<std::size_t>(k)] = w.pane(k)->zoom();
  r.phi_deg = 35;
  r.theta_deg = 20;
  // The grid the panes fill (no margin; the bottom-right pane ends it).
  r.width_px = w.pane(3)->geometry().right() + 1;
  r.height_px = w.pane(3)->geometry().bottom() + 1;
  r.trajectories = r.highlight = true;
  ASSERT_GE(r.width_px, 400);

  const fs::path png = dir_->path() / "four.png";
  w.save_view(png);
  const QImage saved(QString::fromStdString(png.string()));
  ASSERT_FALSE(saved.isNull());
  const QImage expected(QString::fromStdString(run_four_pane(w.scene(), frame, r, dir_->path() / "expected").string()));
  ASSERT_EQ(saved.size(), expected.size());
  EXPECT_EQ(saved.width(), r.width_px);
  // The same renderer on the same geometry: every pixel within 2 levels (room for the
  // offscreen GL's rounding; a different view, zoom, frame or missing path moves hundreds).
  EXPECT_EQ(differing_pixels(saved, expected, 2), 0);

  EXPECT_GT(trajectory_pixels(saved), 2000) << "the landmarks' paths";
  const auto [checked, shank] = highlight_at_midpoints(saved, w.scene(), frame, r, kShank);
  EXPECT_GE(checked, 3);
  EXPECT_EQ(shank, checked) << "the picked shank in the highlight colour at its midpoint";
  const auto [thigh_checked, thigh] = highlight_at_midpoints(saved, w.scene(), frame, r, kThigh);
  EXPECT_EQ(thigh, thigh_checked);

  // Trajectories off, nothing picked: no path pixels, the shank in its side's colour.
  QTest::keyClick(&w, Qt::Key_T);
  QTest::keyClick(&w, Qt::Key_Escape);
  const fs::path plain = dir_->path() / "plain.png";
  w.save_view(plain);
  const QImage off(QString::fromStdString(plain.string()));
  EXPECT_LT(trajectory_pixels(off), 50) << "paths drawn with the trajectories off";
  const auto [off_checked, off_shank] = highlight_at_midpoints(off, w.scene(), frame, r, kShank);
  EXPECT_GE(off_checked, 3);
  EXPECT_EQ(off_shank, 0);
}

TEST_F(ViewSave, TheCommandLinesSaveDrawsTheFourPanesFittedToTheTrial) {
  const fs::path png = dir_->path() / "cli.png";
  const auto scene = kinelab_view::load_scene(run_dir(), {});
  const Eigen::Index frame = scene.points.frames() / 3;
  const auto run = kinelab::test::run_kinelab({"view", "--phi", "-30", "--theta", "10", "--frame", std::to_string(frame),
                                               "--trajectories", "--pick", "left_hip-left_knee,left_knee-left_ankle",
                                               "--save", png.string(), run_dir().string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // Without a window each pane fits the whole trial as a 800 x 600 pane would (half of the
  // 1600 x 1200 picture), as docs/viewing.md says.
  FourPaneRequest r;
  const kr::View views[4] = {kr::plane_view(kr::Plane::sagittal), kr::plane_view(kr::Plane::frontal),
                             kr::plane_view(kr::Plane::transverse), kr::View::from_degrees(-30, 10)};
  for (std::size_t k = 0; k < 4; ++k) r.zooms[k] = kinelab_view::fit_zoom(scene.points, views[k], {800, 600});
  r.phi_deg = -30;
  r.theta_deg = 10;
  r.width_px = 1600;
  r.height_px = 1200;
  r.trajectories = r.highlight = true;
  const QImage saved(QString::fromStdString(png.string()));
  const QImage expected(QString::fromStdString(run_four_pane(scene, frame, r, dir_->path() / "cli-expected").string()));
  ASSERT_FALSE(saved.isNull());
  ASSERT_EQ(saved.size(), expected.size());
  EXPECT_EQ(differing_pixels(saved, expected, 2), 0);  // as above
  EXPECT_GT(trajectory_pixels(saved), 2000);
  long highlight = 0;  // the events' labels may veil a midpoint here: the colour is counted
  for (int y = 0; y < saved.height(); ++y)
    for (int x = 0; x < saved.width(); ++x) highlight += near_colour(saved.pixel(x, y), 0x00, 0xc0, 0xc0, 12);
  EXPECT_GT(highlight, 150) << "the picked links highlighted";
}

TEST_F(ViewSave, WithoutADisplayTheSaveStartsAVirtualOneAndDrawsTheSamePicture) {
  // The test runs under xvfb-run: DISPLAY emptied, the viewer must start an Xvfb of its own.
  const fs::path with = dir_->path() / "with_display.png", without = dir_->path() / "without_display.png";
  const std::vector<std::string> args = {"view", "--frame", "20", "--save"};
  auto command = [&](const fs::path& png) {
    auto a = args;
    a.push_back(png.string());
    a.push_back(run_dir().string());
    return a;
  };
  const auto shown = kinelab::test::run_kinelab(command(with));
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  const auto headless = kinelab::test::run_kinelab(command(without), {"DISPLAY=", "WAYLAND_DISPLAY=", "XAUTHORITY="});
  ASSERT_EQ(headless.exit_code, 0) << headless.err;
  EXPECT_NE(headless.out.find("wrote " + without.string()), std::string::npos) << headless.out;
  const QImage a(QString::fromStdString(with.string())), b(QString::fromStdString(without.string()));
  ASSERT_FALSE(a.isNull());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(differing_pixels(a, b, 2), 0);  // the same renderer on the same kind of server
  // Without DISPLAY and without Xvfb on PATH: an error that says what to do, no picture.
  const fs::path none = dir_->path() / "no_server.png";
  const auto refused = kinelab::test::run_kinelab(command(none), {"DISPLAY=", "WAYLAND_DISPLAY=", "PATH=/nonexistent"});
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_NE(refused.err.find("--save's renderers (VTK) need a display, there is none and no Xvfb on PATH: "),
            std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("install Xvfb"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(none));
}

TEST_F(ViewSave, TheFreeViewAloneIsRenderSticksPictureWithThePathsAndTheHighlight) {
  // The points file with the model (no events, as above); the free view alone: render.stick.
  MainWindow w;
  w.open_target(run_dir() / "points3d.csv", kinelab::test::source_dir() / "configs/models/hurdler.yaml");
  w.set_four_panes(false);
  ASSERT_TRUE(kinelab_view_test::show_active(w));
  auto* pane = w.free_pane();
  pane->set_orbit({-40, 15});
  const Eigen::Index frame = w.scene().points.frames() / 2;
  w.show_frame_of_clock(frame);
  w.pick_by_names(std::string(kThigh[0]) + "-" + kThigh[1] + "," + kShank[0] + "-" + kShank[1]);
  const fs::path plain = dir_->path() / "free-plain.png", marked = dir_->path() / "free-marked.png";
  w.set_trajectories(false);
  QTest::keyClick(&w, Qt::Key_Escape);  // no pick
  w.save_view(plain);
  w.pick_by_names(std::string(kThigh[0]) + "-" + kThigh[1] + "," + kShank[0] + "-" + kShank[1]);
  w.set_trajectories(true);
  w.save_view(marked);
  const QImage off(QString::fromStdString(plain.string())), on(QString::fromStdString(marked.string()));
  ASSERT_FALSE(on.isNull());
  EXPECT_LT(trajectory_pixels(off), 50);
  EXPECT_GT(trajectory_pixels(on), 2000) << "the paths through the whole trial, not one frame's window";
  // render.stick's pane inside its image (canvas_layout), the free pane's view and zoom.
  const auto layout = kinelab_draw::canvas_layout(on.width(), on.height());
  const kr::Viewport vp(pane->view(), pane->zoom(), layout.pane());
  for (const auto* link : {kThigh, kShank}) {
    const auto& pts = w.scene().points;
    const auto seg = vp.line(pts.at(frame, *pts.landmark_index(link[0])), pts.at(frame, *pts.landmark_index(link[1])));
    ASSERT_TRUE(seg && (seg->b - seg->a).norm() > 12) << link[0];
    const Eigen::Vector2d mid = 0.5 * (seg->a + seg->b);
    const QPoint px(layout.left + static_cast<int>(std::lround(mid.x())),
                    layout.top + static_cast<int>(std::lround(mid.y())));
    int lit = 0, lit_off = 0;  // highlight-coloured pixels within 3 px (as highlight_at_midpoints)
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) {
        lit += near_colour(on.pixel(px + QPoint(dx, dy)), 0x00, 0xc0, 0xc0, 12);
        lit_off += near_colour(off.pixel(px + QPoint(dx, dy)), 0x00, 0xc0, 0xc0, 12);
      }
    EXPECT_GE(lit, 3) << link[0] << "-" << link[1] << " highlighted at its midpoint";
    EXPECT_EQ(lit_off, 0) << "not picked, not highlighted";
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // On the stack: destroyed before Qt's statics, which the file dialogs' icons use (a static
  // QApplication outliving them crashes at exit).
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
