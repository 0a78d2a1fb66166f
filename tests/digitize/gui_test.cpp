// The digitizer's real window driven by QTest events under Xvfb, on a synthetic image
// sequence the test writes: clicks give the expected CSV, undo/redo and skip work, a killed
// session resumes, a grab of the window shows the overlay where the points are, and the view
// (VTK's Qt widget) shows exactly the picture it composed.
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <QApplication>
#include <QCursor>
#include <QImage>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>

#include <kinelab/error.hpp>

#include "main_window.hpp"
#include "plugin_reader.hpp"
#include "session_file.hpp"
#include "support/stock_plugin.hpp"
#include "support/surface_pixels.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using kinelab_digitize::MainWindow;
using kinelab_digitize::Position;

QApplication& app() {
  static int argc = 1;
  static char name[] = "digitize_gui_test";
  static char* argv[] = {name, nullptr};
  static QApplication a(argc, argv);
  return a;
}

// Six 200x150 frames (a dark textured grey, none of the overlay's colours) and a body model
// of three landmarks with two stick links.
void make_inputs(const fs::path& dir) {
  fs::create_directories(dir / "frames");
  for (int k = 0; k < 6; ++k) {
    QImage img(200, 150, QImage::Format_RGB888);
    for (int y = 0; y < 150; ++y)
      for (int x = 0; x < 200; ++x) {
        const int g = 50 + ((x / 10 + y / 10 + k) % 2) * 20;
        img.setPixel(x, y, qRgb(g, g, g));
      }
    // frame10 after frame9: the natural order is what the test's frame numbers assume.
    ASSERT_TRUE(img.save(QString::fromStdString((dir / "frames" / ("frame" + std::to_string(k * 5) + ".png")).string())));
  }
  std::ofstream(dir / "model.yaml") << "name: three\nlandmarks: [hip, knee, ankle]\n"
                                       "links:\n  - {from: hip, to: knee}\n  - {from: knee, to: ankle}\n";
}

kinelab_digitize::DigitizerOptions options(const fs::path& dir) {
  kinelab_digitize::DigitizerOptions o;
  o.frames = dir / "frames";
  o.model = dir / "model.yaml";
  o.out = dir / "cam1.csv";
  o.camera = "cam1";
  o.fps = 50;
  return o;
}

// Clicks the view at image point (u, v) and returns the image point the click landed on
// (the widget point is whole pixels, so it is up to half a widget pixel from (u, v)).
Eigen::Vector2d click(MainWindow& w, double u, double v) {
  const QPoint at = w.frame_view()->image_to_widget({u, v}).toPoint();
  QTest::mouseClick(w.frame_view(), Qt::LeftButton, Qt::NoModifier, at);
  return w.frame_view()->widget_to_image(QPointF(at));
}

std::shared_ptr<const kinelab::Points2D> read_csv(const fs::path& file) {
  const auto plugin = kinelab::test::stock_plugin("input_points2d");
  return plugin.run({{"file", file.string()}, {"camera", "cam1"}, {"fps", 50}}, {}).one<kinelab::Points2D>("points");
}

// Shown on the screen and made the application's active window: Qt matches shortcuts (the
// menus' keys) only while a window is active, and Xvfb has no window manager to activate it.
bool show_active(MainWindow& w) {
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return false;
  QApplication::setActiveWindow(&w);
  return QApplication::activeWindow() == &w;
}
void show(MainWindow& w) { ASSERT_TRUE(show_active(w)); }

TEST(DigitizeGui, ClicksProduceTheExpectedCsvAndUndoRedoSkipWork) {
  app();
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  MainWindow w(options(dir.path()));
  show(w);
  const Eigen::Vector2d hip = click(w, 50, 40), knee = click(w, 60, 80), ankle = click(w, 55, 120);
  EXPECT_EQ(w.session().position(), (Position{1, 0})) << "after the last landmark, the next frame";
  const Eigen::Vector2d hip1 = click(w, 52, 41);
  auto p = read_csv(dir / "cam1.csv");
  ASSERT_EQ(p->frames(), 6);
  ASSERT_EQ(p->landmarks, (std::vector<std::string>{"hip", "knee", "ankle"}));
  // The CSV holds the clicked image points exactly (shortest round-trip numbers).
  EXPECT_EQ(p->u(0, 0), hip.x());
  EXPECT_EQ(p->v(0, 0), hip.y());
  EXPECT_EQ(p->u(0, 1), knee.x());
  EXPECT_EQ(p->v(0, 2), ankle.y());
  EXPECT_EQ(p->u(1, 0), hip1.x());
  EXPECT_FALSE(p->has(1, 1));
  // Each click is within a widget pixel of where it was aimed (the view is scaled ≥ 1).
  EXPECT_NEAR(hip.x(), 50, 1.0);
  EXPECT_NEAR(ankle.y(), 120, 1.0);

  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);  // undo the frame-1 hip
  p = read_csv(dir / "cam1.csv");
  EXPECT_FALSE(p->has(1, 0));
  EXPECT_EQ(w.session().position(), (Position{1, 0}));
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);  // redo
  EXPECT_EQ(read_csv(dir / "cam1.csv")->u(1, 0), hip1.x());
  QTest::keyClick(&w, Qt::Key_S);  // skip the knee of frame 1
  EXPECT_EQ(w.session().position(), (Position{1, 2}));
  QTest::keyClick(&w, Qt::Key_Right);  // next frame, same landmark
  EXPECT_EQ(w.session().position(), (Position{2, 2}));
  QTest::keyClick(&w, Qt::Key_Up);  // previous landmark
  EXPECT_EQ(w.session().position(), (Position{2, 1}));
  // The distance from the previous frame's point is shown.
  QTest::keyClick(&w, Qt::Key_Left);
  QTest::keyClick(&w, Qt::Key_Up);  // frame 1, hip: placed, frame 0's hip placed
  const double d = (hip1 - hip).norm();
  EXPECT_TRUE(w.status_text().contains(QString("Distance from previous frame: %1 px").arg(d, 0, 'f', 1)))
      << w.status_text().toStdString();
}

TEST(DigitizeGui, SpaceAcceptsThePrediction) {
  app();
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  MainWindow w(options(dir.path()));
  show(w);
  const Eigen::Vector2d hip = click(w, 70, 30);
  QTest::keyClick(&w, Qt::Key_Right);
  QTest::keyClick(&w, Qt::Key_Up);  // frame 1, hip: the prediction is frame 0's point
  ASSERT_EQ(w.session().position(), (Position{1, 0}));
  QTest::keyClick(&w, Qt::Key_Space);
  const auto p = read_csv(dir / "cam1.csv");
  EXPECT_EQ(p->u(1, 0), hip.x());
  EXPECT_EQ(p->v(1, 0), hip.y());
}

TEST(DigitizeGui, TheCursorStartsAtThePrediction) {
  app();
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  MainWindow w(options(dir.path()));
  show(w);
  click(w, 70, 30);
  click(w, 80, 60);
  click(w, 90, 100);  // frame 1, hip now: the prediction is frame 0's hip
  ASSERT_EQ(w.session().position(), (Position{1, 0}));
  const Eigen::Vector2d predicted = *w.session().prediction();
  const QPoint cursor = w.frame_view()->mapFromGlobal(QCursor::pos());
  const Eigen::Vector2d at = w.frame_view()->widget_to_image(QPointF(cursor));
  // The cursor is on whole screen pixels: within a widget pixel of the prediction in x and y.
  EXPECT_LT((w.frame_view()->image_to_widget(at) - w.frame_view()->image_to_widget(predicted)).manhattanLength(), 2.0);
}

TEST(DigitizeGui, DraggingAPointMovesItAndUndoRestoresIt) {
  app();
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  MainWindow w(options(dir.path()));
  show(w);
  const Eigen::Vector2d hip = click(w, 100, 50);
  const QPoint from = w.frame_view()->image_to_widget(hip).toPoint();
  const QPoint to = w.frame_view()->image_to_widget({120, 70}).toPoint();
  QTest::mousePress(w.frame_view(), Qt::LeftButton, Qt::NoModifier, from);
  QMouseEvent move(QEvent::MouseMove, QPointF(to), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(w.frame_view(), &move);
  QTest::mouseRelease(w.frame_view(), Qt::LeftButton, Qt::NoModifier, to);
  const Eigen::Vector2d moved = w.frame_view()->widget_to_image(QPointF(to));
  auto p = read_csv(dir / "cam1.csv");
  EXPECT_EQ(p->u(0, 0), moved.x());
  EXPECT_EQ(p->v(0, 0), moved.y());
  EXPECT_EQ(w.session().position(), (Position{0, 1})) << "a drag does not move the session on";
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(read_csv(dir / "cam1.csv")->u(0, 0), hip.x());
}

// Frames with a textured blob moving 2.5 px a frame to the right and 1.5 px down.
Eigen::Vector2d blob_at(int k) { return {50.0 + 2.5 * k, 40.0 + 1.5 * k}; }
void make_blob_frames(const fs::path& dir, int frames) {
  fs::create_directories(dir / "frames");
  for (int k = 0; k < frames; ++k) {
    QImage img(200, 150, QImage::Format_RGB888);
    const Eigen::Vector2d c = blob_at(k);
    for (int y = 0; y < 150; ++y)
      for (int x = 0; x < 200; ++x) {
        const double dx = x - c.x(), dy = y - c.y();
        const double e = std::exp(-(dx * dx + dy * dy) / 72.0);
        const int g = static_cast<int>(std::lround(60 + 150 * e * (0.6 + 0.4 * std::cos(0.9 * dx) * std::cos(0.7 * dy + 0.5 * dx))));
        img.setPixel(x, y, qRgb(g, g, g));
      }
    ASSERT_TRUE(img.save(QString::fromStdString((dir / "frames" / ("f" + std::to_string(k) + ".png")).string())));
  }
  std::ofstream(dir / "model.yaml") << "name: one\nlandmarks: [marker]\n";
}

TEST(DigitizeGui, TrackingRunsAheadOnAWorkerAndFillsTheFrames) {
  app();
  kinelab::test::TempDir dir;
  const int frames = 12;
  make_blob_frames(dir.path(), frames);
  MainWindow w(options(dir.path()));
  show(w);
  const Eigen::Vector2d start = click(w, blob_at(0).x(), blob_at(0).y());
  QTest::keyClick(&w, Qt::Key_Left);  // the click moved on to frame 1: back to frame 0
  ASSERT_EQ(w.session().position(), (Position{0, 0}));
  QTest::keyClick(&w, Qt::Key_T);
  // The window keeps processing events while the worker tracks; it reports the end.
  QTRY_VERIFY_WITH_TIMEOUT(w.status_text().contains("stopped: last frame reached"), 30000);
  const auto p = read_csv(dir / "cam1.csv");
  for (int k = 1; k < frames; ++k) {
    ASSERT_TRUE(p->has(k, 0)) << "frame " << k;
    // Within 1 px of the blob's centre, plus the click's own offset from it (< 0.2 px at
    // this zoom): the tracker carries the start point's offset along.
    const Eigen::Vector2d truth = blob_at(k) + (start - blob_at(0));
    EXPECT_LT((Eigen::Vector2d(p->u(k, 0), p->v(k, 0)) - truth).norm(), 1.0) << "frame " << k;
  }
  // Tracked points are ordinary changes: undo removes the last one.
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_FALSE(read_csv(dir / "cam1.csv")->has(frames - 1, 0));
}

TEST(DigitizeGui, InTrajectoryModeAnotherFramesPointIsDraggedOverThisFrame) {
  app();
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  MainWindow w(options(dir.path()));
  show(w);
  // The hip in frames 0 and 1 (skipping knee and ankle), which ends on frame 2's hip.
  const Eigen::Vector2d hip0 = click(w, 30, 30);
  QTest::keyClick(&w, Qt::Key_S);
  QTest::keyClick(&w, Qt::Key_S);
  click(w, 150, 100);
  QTest::keyClick(&w, Qt::Key_S);
  QTest::keyClick(&w, Qt::Key_S);
  ASSERT_EQ(w.session().position(), (Position{2, 0}));
  QTest::keyClick(&w, Qt::Key_J);  // the hip's trajectory over frame 2
  const QPoint from = w.frame_view()->image_to_widget(hip0).toPoint();
  const QPoint to = w.frame_view()->image_to_widget({40, 45}).toPoint();
  QTest::mousePress(w.frame_view(), Qt::LeftButton, Qt::NoModifier, from);
  QMouseEvent move(QEvent::MouseMove, QPointF(to), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(w.frame_view(), &move);
  QTest::mouseRelease(w.frame_view(), Qt::LeftButton, Qt::NoModifier, to);
  const Eigen::Vector2d moved = w.frame_view()->widget_to_image(QPointF(to));
  const auto p = read_csv(dir / "cam1.csv");
  EXPECT_EQ(p->u(0, 0), moved.x()) << "frame 0's hip moved while frame 2 is shown";
  EXPECT_EQ(p->v(0, 0), moved.y());
  EXPECT_FALSE(p->has(2, 0));
  EXPECT_EQ(w.session().position(), (Position{2, 0}));
}

TEST(DigitizeGui, BrightnessContrastAndZoomKeys) {
  app();
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  MainWindow w(options(dir.path()));
  show(w);
  auto grey_at = [&](const Eigen::Vector2d& uv) {
    return QColor(w.frame_view()->grab().toImage().pixel(w.frame_view()->image_to_widget(uv).toPoint())).red();
  };
  const Eigen::Vector2d spot(5, 5);  // frame 0: grey 50 there (make_inputs)
  ASSERT_EQ(grey_at(spot), 50);
  QTest::keyClick(&w, Qt::Key_B);  // +10
  EXPECT_EQ(grey_at(spot), 60);
  QTest::keyClick(&w, Qt::Key_C);  // contrast ×1.1 about 128: (50 − 128)·1.1 + 128 + 10 = 52.2
  EXPECT_EQ(grey_at(spot), 52);
  // The settings are in the session file.
  const auto saved = kinelab_digitize::load_session(kinelab_digitize::session_file_for(dir / "cam1.csv"));
  EXPECT_EQ(saved.session.view.brightness, 10);
  EXPECT_NEAR(saved.session.view.contrast, 1.1, 1e-12);
  // Zoom in about the view's centre: image points move away from it by the factor 1.25.
  const QPointF centre(w.frame_view()->width() / 2.0, w.frame_view()->height() / 2.0);
  const QPointF before = w.frame_view()->image_to_widget(spot) - centre;
  QTest::keyClick(&w, Qt::Key_Plus);
  const QPointF after = w.frame_view()->image_to_widget(spot) - centre;
  EXPECT_NEAR(after.x(), 1.25 * before.x(), 1e-9);
  EXPECT_NEAR(after.y(), 1.25 * before.y(), 1e-9);
  QTest::keyClick(&w, Qt::Key_0);  // fit again
  EXPECT_NEAR((w.frame_view()->image_to_widget(spot) - centre).x(), before.x(), 1e-9);
}

// Existing files open for correction through the stock readers (input.dltdv,
// input.deeplabcut), with the format guessed from the first line.
TEST(DigitizeOpen, DltdvAndDeepLabCutFilesOpenThroughTheirPlugins) {
  const fs::path data = fs::path(KINELAB_SOURCE_DIR) / "tests/io/data";
  using kinelab_digitize::PointsFormat;
  ASSERT_EQ(kinelab_digitize::guess_points_format(data / "dltdv_xypts.csv"), PointsFormat::dltdv);
  ASSERT_EQ(kinelab_digitize::guess_points_format(data / "deeplabcut_single.csv"), PointsFormat::deeplabcut);
  ASSERT_EQ(kinelab_digitize::guess_points_format(data / "points2d_top_left.csv"), PointsFormat::points2d);
  // The file's values (tests/io/data/dltdv_xypts.csv: pt1_cam2 = 110, 210 in its first row).
  const auto cam2 = kinelab_digitize::read_points(data / "dltdv_xypts.csv", PointsFormat::dltdv, "cam2", 100);
  EXPECT_EQ(cam2.u(0, 0), 110.0);
  EXPECT_EQ(cam2.v(0, 0), 210.0);
  EXPECT_EQ(cam2.first_frame, 1);
  EXPECT_THROW(kinelab_digitize::read_points(data / "dltdv_xypts.csv", PointsFormat::dltdv, "cam9", 100), kinelab::Error);
  const auto dlc = kinelab_digitize::read_points(data / "deeplabcut_single.csv", PointsFormat::deeplabcut, "cam1", 100);
  EXPECT_EQ(dlc.landmarks, (std::vector<std::string>{"knee", "ankle"}));
  EXPECT_EQ(dlc.u(0, 0), 10.5);
  EXPECT_FALSE(dlc.has(0, 1)) << "likelihood 0.3, under the reader's default threshold";
}

TEST(DigitizeOpen, AWindowOpensADltdvFileForCorrectionOnTheFootagesFrames) {
  app();
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  auto o = options(dir.path());
  o.points = fs::path(KINELAB_SOURCE_DIR) / "tests/io/data/dltdv_xypts.csv";
  MainWindow w(o);
  EXPECT_FALSE(w.resumed());
  EXPECT_EQ(w.session().points().landmarks, (std::vector<std::string>{"pt1", "pt2"}));
  ASSERT_EQ(w.session().frames(), 6);
  EXPECT_FALSE(w.session().point(0, 0)) << "DLTdv numbers frames from 1: nothing in frame 0";
  EXPECT_EQ(w.session().point(1, 0)->x(), 100.0);
  EXPECT_EQ(w.session().point(3, 1)->y(), 402.0);
  // Its points are now in the session's own CSV; the DLTdv file is not written.
  EXPECT_EQ(read_csv(dir / "cam1.csv")->u(1, 0), 100.0);
}

// The child run of the kill test: places points, then kills itself (SIGKILL: no handler,
// no clean-up runs).
int child_place_and_kill(const fs::path& dir) {
  app();
  MainWindow w(options(dir));
  if (!show_active(w)) return 3;
  click(w, 30, 30);
  click(w, 40, 60);
  click(w, 50, 90);
  click(w, 31, 32);
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);  // one undone change in the history
  ::raise(SIGKILL);
  return 4;
}

TEST(DigitizeGui, AKilledSessionResumesWhereItStopped) {
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const int status = std::system(("'" + self + "' --child-place-and-kill '" + dir.path().string() + "'").c_str());
  ASSERT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGKILL))
      << "the child was not killed: status " << status;
  app();
  MainWindow w(options(dir.path()));
  EXPECT_TRUE(w.resumed());
  EXPECT_EQ(w.session().position(), (Position{1, 0})) << "where the child stopped (after its undo)";
  EXPECT_TRUE(w.session().point(0, 2));
  EXPECT_FALSE(w.session().point(1, 0));
  ASSERT_EQ(w.session().undo_history().size(), 3u);
  ASSERT_EQ(w.session().redo_history().size(), 1u);
  show(w);
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);  // the child's undone click, redone
  EXPECT_TRUE(read_csv(dir / "cam1.csv")->has(1, 0));
}

TEST(DigitizeGui, ScreenshotShowsTheOverlayWhereThePointsAre) {
  app();
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  MainWindow w(options(dir.path()));
  show(w);
  const Eigen::Vector2d hip = click(w, 40, 30), knee = click(w, 120, 70);
  QTest::keyClick(&w, Qt::Key_Up);  // back to frame 0's knee (the current landmark)
  QTest::keyClick(&w, Qt::Key_Left);
  ASSERT_EQ(w.session().position(), (Position{0, 1}));
  const QImage shot = w.frame_view()->grab().toImage();
  ASSERT_TRUE(shot.save(QString::fromStdString((dir / "shot.png").string())));
  auto colour = [&](const Eigen::Vector2d& uv) { return QColor(shot.pixel(w.frame_view()->image_to_widget(uv).toPoint())); };
  // Placed point: cyan; the current landmark's point: magenta; the middle of the hip–knee
  // stick link: the stick colour (yellow); a spot away from the figure: the frame's grey.
  EXPECT_EQ(colour(hip), QColor(0, 255, 255));
  EXPECT_EQ(colour(knee), QColor(255, 0, 255));
  const QColor mid = colour((hip + knee) / 2);
  EXPECT_EQ(mid, QColor(255, 220, 0)) << mid.name().toStdString();
  const QColor away = colour({180, 140});
  EXPECT_EQ(away.red(), away.green());
  EXPECT_LT(away.red(), 100);
}

// The frame view is VTK's Qt widget, and what it shows is the picture the view composed (the
// camera picture at the zoom, the overlay by the CPU Context2D device) pixel for pixel: the
// texture upload and the blit neither move, flip, scale nor blend it. Zoomed in on the hip
// point so the camera picture is scaled and the overlay is in it.
TEST(DigitizeGui, TheFrameViewIsVtksQtWidgetShowingItsPictureExactly) {
  app();
  kinelab::test::TempDir dir;
  make_inputs(dir.path());
  MainWindow w(options(dir.path()));
  show(w);
  ASSERT_NE(qobject_cast<QVTKOpenGLNativeWidget*>(w.frame_view()), nullptr);
  const Eigen::Vector2d hip = click(w, 40, 30);
  click(w, 120, 70);
  w.frame_view()->zoom_on(hip, 2.0);
  const QImage shot = w.frame_view()->grab().toImage();
  const kinelab_draw::RgbImage& painted = w.frame_view()->painted();
  ASSERT_EQ(painted.width_px, shot.width());
  ASSERT_EQ(painted.height_px, shot.height());
  EXPECT_EQ(kinelab::test::pixels_differing(shot, painted), 0) << "of " << shot.width() * shot.height() << " pixels";
  EXPECT_EQ(QColor(shot.pixel(w.frame_view()->image_to_widget(hip).toPoint())), QColor(0, 255, 255)) << "the hip's point";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--child-place-and-kill") return child_place_and_kill(argv[2]);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
