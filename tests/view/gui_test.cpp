// The viewer's window under Xvfb, driven with QTest events, on a run folder the test makes:
// configs/hurdling.yaml without its render stages (tests/support/stock_config.*), run by the
// CLI. Play advances frames; a drag turns the free view by the expected φ/θ; clicking two
// links shows their angle equal to metric.relative_angle's (series.csv) at that frame; the
// saved PNG/SVG (render.stick) is not blank; the pane draws the links where the projection
// puts them; the pane is VTK's Qt widget showing the CPU device's picture exactly; a rubber
// band zooms to its rectangle; trajectories draw more.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <QApplication>
#include <QImage>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/io/c3d.hpp>
#include <kinelab/io/c3d_convert.hpp>
#include <kinelab/io/csv_table.hpp>

#include "canvas_layout.hpp"
#include "event_slider.hpp"
#include "main_window.hpp"
#include "picking.hpp"
#include "run_folder_fixture.hpp"
#include "stick_pane.hpp"
#include "support/stock_config.hpp"
#include "support/surface_pixels.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using kinelab_view::MainWindow;

using kinelab_view_test::show_active;

QPoint at(const Eigen::Vector2d& p) { return QPoint(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))); }

bool is_white(QRgb c) { return qRed(c) > 245 && qGreen(c) > 245 && qBlue(c) > 245; }

std::size_t link_index(const kinelab_view::Scene& s, const std::string& from, const std::string& to) {
  for (std::size_t i = 0; i < s.links.size(); ++i)
    if ((s.links[i].from_name == from && s.links[i].to_name == to) || (s.links[i].from_name == to && s.links[i].to_name == from))
      return i;
  throw std::runtime_error("no link " + from + "-" + to + " in the model");
}

// A whole pixel on link `link` in `pane` at frame `frame` that the picker gives to that
// link (the legs overlap in some views: a point nearer another link is passed over).
std::optional<QPoint> point_on(const kinelab_view::StickPane& pane, const kinelab_view::Scene& s, Eigen::Index frame,
                               std::size_t link) {
  const auto vp = pane.viewport();
  const auto seg = vp.line(s.points.at(frame, s.links[link].from), s.points.at(frame, s.links[link].to));
  if (!seg) return std::nullopt;
  for (double t = 0.3; t <= 0.71; t += 0.05) {
    const QPoint p = at(seg->a + t * (seg->b - seg->a));
    if (kinelab_view::pick_link(s, frame, vp, {p.x(), p.y()}) == link) return p;
  }
  return std::nullopt;
}

using ViewGui = kinelab_view_test::RunFolderTest;

TEST_F(ViewGui, OpensTheRunFolderMarksItsEventsAndPlayAdvancesFrames) {
  MainWindow w;
  w.open_target(run_dir());
  ASSERT_TRUE(show_active(w));
  EXPECT_GT(w.scene().points.frames(), 100);
  EXPECT_TRUE(w.scene().model.has_value()) << "the model named in run.json";
  EXPECT_GT(w.scene().links.size(), 10u);
  // Every event of events.csv inside the trial is a tick on the slider.
  const auto events = kinelab::io::read_csv(run_dir() / "events.csv", {.text_columns = {1, 2}});
  ASSERT_GT(events.rows, 0u);
  EXPECT_EQ(w.slider()->event_frames().size(), events.rows);
  EXPECT_EQ(w.clock().frame(), 0);
  QTest::keyClick(&w, Qt::Key_Space);  // Play/Pause's shortcut
  EXPECT_TRUE(w.clock().playing());
  QTest::qWait(400);
  const auto played = w.clock().frame();
  EXPECT_GT(played, 0) << "0.4 s of playing shows later frames";
  EXPECT_EQ(w.slider()->value(), played) << "the slider follows";
  QTest::keyClick(&w, Qt::Key_Space);
  EXPECT_FALSE(w.clock().playing());
  const auto paused = w.clock().frame();
  QTest::qWait(150);
  EXPECT_EQ(w.clock().frame(), paused) << "paused: the frame holds";
  QTest::keyClick(&w, Qt::Key_Right);
  EXPECT_EQ(w.clock().frame(), paused + 1);
  QTest::keyClick(&w, Qt::Key_Left);
  QTest::keyClick(&w, Qt::Key_Left);
  EXPECT_EQ(w.clock().frame(), paused - 1);
}

TEST_F(ViewGui, ADragTurnsTheFreeViewByHalfADegreePerPixel) {
  MainWindow w;
  w.open_target(run_dir());
  ASSERT_TRUE(show_active(w));
  auto* pane = w.free_pane();
  pane->set_orbit({});
  const QPoint from(pane->width() / 2, pane->height() / 2);
  QTest::mousePress(pane, Qt::LeftButton, Qt::NoModifier, from);
  QTest::mouseRelease(pane, Qt::LeftButton, Qt::NoModifier, from + QPoint(60, -30));
  // 60 px right: φ + 30°; 30 px up: θ + 15° (kDegreesPerPixel = 0.5).
  EXPECT_DOUBLE_EQ(pane->orbit().phi_deg, 30.0);
  EXPECT_DOUBLE_EQ(pane->orbit().theta_deg, 15.0);
  EXPECT_NE(w.view_text().indexOf(QString::fromUtf8("\u03c6 = 30.0\u00b0, \u03b8 = 15.0\u00b0")), -1)
      << w.view_text().toStdString();
  // A fixed plane does not turn.
  QTest::mousePress(w.pane(0), Qt::LeftButton, Qt::NoModifier, from);
  QTest::mouseRelease(w.pane(0), Qt::LeftButton, Qt::NoModifier, from + QPoint(60, -30));
  EXPECT_EQ(w.pane(0)->view().phi_rad, 0.0);
}

TEST_F(ViewGui, TwoClickedLinksShowMetricRelativeAnglesValueAtThatFrame) {
  MainWindow w;
  w.open_target(run_dir());
  ASSERT_TRUE(show_active(w));
  const auto& s = w.scene();
  const std::size_t thigh = link_index(s, "left_hip", "left_knee"), shank = link_index(s, "left_knee", "left_ankle");
  // series.csv's knee_angle is metric.relative_angle with a = [left_knee, left_hip], b =
  // [left_knee, left_ankle] on the same filtered points as points3d.csv.
  const auto series = kinelab::io::read_csv(run_dir() / "series.csv");
  const auto time_col = series.column("time_s"), knee_col = series.column("knee_angle");
  ASSERT_TRUE(time_col && knee_col);
  const auto expected_at = [&](Eigen::Index f) {
    const double t = s.points.time_s(f);
    for (std::size_t r = 0; r < series.rows; ++r)
      if (std::abs(series.at(r, *time_col) - t) < 0.25 / s.points.fps) return series.at(r, *knee_col);
    return std::nan("");
  };
  // The frontal pane (index 1) keeps the legs apart; step to a frame where both links are pickable.
  auto* pane = w.pane(1);
  std::optional<QPoint> p_thigh, p_shank;
  Eigen::Index frame = s.points.frames() / 3;
  for (; frame < s.points.frames() - 1; ++frame) {
    w.clock().seek(frame);
    w.clock().step(0);
    if (!s.points.has(frame, s.links[thigh].from) || !s.points.has(frame, s.links[shank].to)) continue;
    if (std::isnan(expected_at(frame)) || std::isnan(expected_at(frame + 1))) continue;
    p_thigh = point_on(*pane, s, frame, thigh);
    p_shank = point_on(*pane, s, frame, shank);
    if (p_thigh && p_shank) break;
  }
  ASSERT_TRUE(p_thigh && p_shank) << "no frame where both links can be clicked";
  QTest::keyClick(&w, Qt::Key_Right);  // shows `frame + 1` through the window's own step
  QTest::keyClick(&w, Qt::Key_Left);
  ASSERT_EQ(w.clock().frame(), frame);
  QTest::mouseClick(pane, Qt::LeftButton, Qt::NoModifier, *p_thigh);
  EXPECT_FALSE(w.shown_angle_deg()) << "one link: no angle yet";
  QTest::mouseClick(pane, Qt::LeftButton, Qt::NoModifier, *p_shank);
  ASSERT_TRUE(w.shown_angle_deg()) << w.angle_text().toStdString();
  // series.csv has 15 significant digits; 0.01° is the check's stated tolerance.
  EXPECT_NEAR(*w.shown_angle_deg(), expected_at(frame), 0.01);
  EXPECT_NE(w.angle_text().indexOf(QString::number(expected_at(frame), 'f', 1).left(4)), -1) << w.angle_text().toStdString();
  // Live: the next frame shows the next frame's angle.
  QTest::keyClick(&w, Qt::Key_Right);
  ASSERT_TRUE(w.shown_angle_deg());
  EXPECT_NEAR(*w.shown_angle_deg(), expected_at(frame + 1), 0.01);
}

TEST_F(ViewGui, ThePaneDrawsTheLinksWhereTheProjectionSaysAndTheSavedPictureIsNotBlank) {
  MainWindow w;
  w.open_target(run_dir());
  w.set_four_panes(false);
  ASSERT_TRUE(show_active(w));
  auto* pane = w.free_pane();
  pane->set_orbit({40, 20});
  const Eigen::Index frame = w.scene().points.frames() / 2;
  w.clock().seek(frame);
  w.clock().step(0);
  QTest::keyClick(&w, Qt::Key_Right);
  QTest::qWait(50);
  const QImage shot = pane->grab().toImage();
  const auto vp = pane->viewport();
  int drawn = 0, checked = 0;
  for (const auto& link : w.scene().links) {
    const auto& pts = w.scene().points;
    if (!pts.has(frame + 1, link.from) || !pts.has(frame + 1, link.to)) continue;
    const auto seg = vp.line(pts.at(frame + 1, link.from), pts.at(frame + 1, link.to));
    if (!seg || (seg->b - seg->a).norm() < 6) continue;
    ++checked;
    const QPoint mid = at(0.5 * (seg->a + seg->b));
    if (!is_white(shot.pixel(mid))) ++drawn;
  }
  ASSERT_GT(checked, 10);
  EXPECT_EQ(drawn, checked) << "every link's midpoint, where eq. 3 puts it, is painted";
  EXPECT_TRUE(is_white(shot.pixel(3, shot.height() - 3))) << "the figure is fitted inside the pane";

  const fs::path png = dir_->path() / "view.png", svg = dir_->path() / "view.svg";
  w.save_view(png);
  QImage saved(QString::fromStdString(png.string()));
  ASSERT_FALSE(saved.isNull());
  long ink = 0, grey_links = 0;
  for (int y = 0; y < saved.height(); ++y)
    for (int x = 0; x < saved.width(); ++x) {
      const QRgb c = saved.pixel(x, y);
      if (!is_white(c)) ++ink;
      // The model's trunk links are #7f7f7f.
      if (std::abs(qRed(c) - 0x7f) < 12 && std::abs(qGreen(c) - 0x7f) < 12 && std::abs(qBlue(c) - 0x7f) < 12) ++grey_links;
    }
  EXPECT_GT(ink, 2000) << "not blank";
  EXPECT_GT(grey_links, 50) << "the stick links in the model's colours";
  // Where: render.stick draws in the pane its canvas layout leaves inside the image, with the
  // viewer's view and zoom, so every link's midpoint by the same Viewport is inked there.
  ASSERT_EQ(saved.width(), std::max(200, pane->width()));
  const auto layout = kinelab_draw::canvas_layout(saved.width(), saved.height());
  const kinelab::render::Viewport in_file(pane->view(), pane->zoom(), layout.pane());
  int inked = 0, placed = 0;
  for (const auto& link : w.scene().links) {
    const auto& pts = w.scene().points;
    if (!pts.has(frame + 1, link.from) || !pts.has(frame + 1, link.to)) continue;
    const auto seg = in_file.line(pts.at(frame + 1, link.from), pts.at(frame + 1, link.to));
    if (!seg || (seg->b - seg->a).norm() < 6) continue;
    ++placed;
    const QPoint mid = at(0.5 * (seg->a + seg->b)) + QPoint(layout.left, layout.top);
    // A 3 x 3 neighbourhood: the file's lines are antialiased and may sit half a pixel over.
    bool any = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) any = any || !is_white(saved.pixel(mid + QPoint(dx, dy)));
    inked += any;
  }
  ASSERT_GT(placed, 10);
  EXPECT_EQ(inked, placed) << "the saved figure is where eq. 3 and the zoom put it";
  w.save_view(svg);
  const std::string text = kinelab::test::read_file(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("polyline"), std::string::npos) << "vector lines";
  EXPECT_THROW(w.save_view(dir_->path() / "view.bmp"), kinelab::Error);
}

// The pane is VTK's Qt widget, and what it shows is the CPU device's picture pixel for pixel
// (the texture upload and the blit neither move, flip, scale nor blend it): exact equality,
// every pixel. The picture has the links (not all white).
TEST_F(ViewGui, ThePaneIsVtksQtWidgetShowingTheCpuDevicesPictureExactly) {
  MainWindow w;
  w.open_target(run_dir());
  w.set_four_panes(false);
  ASSERT_TRUE(show_active(w));
  auto* pane = w.free_pane();
  ASSERT_NE(qobject_cast<QVTKOpenGLNativeWidget*>(pane), nullptr);
  pane->set_orbit({25, 10});
  w.set_trajectories(true);
  const QImage shot = pane->grab().toImage();
  const kinelab_draw::RgbImage& painted = pane->painted();
  ASSERT_EQ(painted.width_px, shot.width());
  ASSERT_EQ(painted.height_px, shot.height());
  long ink = 0;
  for (int y = 0; y < shot.height(); ++y)
    for (int x = 0; x < shot.width(); ++x) ink += !is_white(shot.pixel(x, y));
  EXPECT_EQ(kinelab::test::pixels_differing(shot, painted), 0) << "of " << shot.width() * shot.height() << " pixels";
  EXPECT_GT(ink, 2000);
}

TEST_F(ViewGui, ARubberBandZoomsToItsRectangleAndTrajectoriesDrawMore) {
  MainWindow w;
  w.open_target(run_dir());
  w.set_four_panes(false);
  ASSERT_TRUE(show_active(w));
  auto* pane = w.free_pane();
  const double before = pane->zoom().width_m, px_per_m = pane->viewport().mapping.px_per_m();
  const QPoint a(pane->width() / 4, pane->height() / 4);
  const QPoint b = a + QPoint(pane->width() / 4, pane->height() / 4);  // a quarter of the pane's width
  QTest::mousePress(pane, Qt::RightButton, Qt::NoModifier, a);
  QTest::mouseRelease(pane, Qt::RightButton, Qt::NoModifier, b);
  // Same aspect as the pane: the new width is the rectangle's width in metres.
  EXPECT_NEAR(pane->zoom().width_m, (b.x() - a.x()) / px_per_m, 1e-9);
  EXPECT_LT(pane->zoom().width_m, 0.3 * before);
  QTest::mouseDClick(pane, Qt::LeftButton, Qt::NoModifier, a);
  EXPECT_NEAR(pane->zoom().width_m, before, 1e-9) << "a double click fits the trial again";

  const auto count_ink = [&] {
    const QImage img = pane->grab().toImage();
    long n = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) n += !is_white(img.pixel(x, y));
    return n;
  };
  const long without = count_ink();
  QTest::keyClick(&w, Qt::Key_T);
  const long with = count_ink();
  EXPECT_GT(with, without + 1000) << "the landmarks' paths over the trial";
}

TEST_F(ViewGui, OpensAPointsFileWithAModelAndRefusesWhatIsNotThere) {
  MainWindow w;
  w.open_target(run_dir() / "points3d.csv", kinelab::test::source_dir() / "configs/models/hurdler.yaml");
  EXPECT_GT(w.scene().links.size(), 10u);
  EXPECT_TRUE(w.scene().events.events.empty()) << "a file alone has no events";
  try {
    w.open_target(dir_->path() / "nothing-here");
    FAIL() << "opened a missing folder";
  } catch (const kinelab::Error& e) {
    EXPECT_NE(std::string(e.what()).find("nothing-here"), std::string::npos) << e.what();
  }
  EXPECT_GT(w.scene().links.size(), 10u) << "a failed open keeps what was shown";
}

TEST_F(ViewGui, OpensAC3dThroughTheStockReaderWithTheSamePoints) {
  MainWindow csv;
  csv.open_target(run_dir());
  // The run's points written as a C3D (mm, Y up) by the SDK, read back through input.c3d.
  const fs::path file = dir_->path() / "run.c3d";
  {
    std::ofstream out(file, std::ios::binary);
    kinelab::io::write_c3d(out, kinelab::io::c3d_from_kinelab(csv.scene().points, nullptr, {}, {}));
  }
  MainWindow w;
  w.open_target(file, kinelab::test::source_dir() / "configs/models/hurdler.yaml");
  const auto& a = csv.scene().points;
  const auto& b = w.scene().points;
  ASSERT_EQ(b.frames(), a.frames());
  ASSERT_EQ(b.landmarks, a.landmarks);
  EXPECT_EQ(w.scene().links.size(), csv.scene().links.size());
  // C3D stores 32-bit floats in mm: the farthest point (5.7 m) is kept to 5700 · 2^-24 mm ≈ 3.4e-7 m.
  double worst = 0;
  for (Eigen::Index f = 0; f < a.frames(); ++f)
    for (Eigen::Index l = 0; l < a.landmark_count(); ++l) {
      ASSERT_EQ(a.has(f, l), b.has(f, l)) << "frame " << f << " landmark " << l;
      if (a.has(f, l)) worst = std::max(worst, (a.at(f, l) - b.at(f, l)).norm());
    }
  EXPECT_LT(worst, 1e-6);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
