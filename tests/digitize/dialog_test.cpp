// The digitizer's File menu through its real dialogs (Qt's own, DontUseNativeDialog), driven
// with QTest under Xvfb: the menu's keys open the dialog, the path is typed into its file name
// field and its accept button clicked. Opening a frame folder shows those frames and records
// them in the session; opening a 2D file for correction loads its points (and saves them into
// the session's CSV); "Save as" writes the points to the new CSV.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QTest>

#include "main_window.hpp"
#include "session_file.hpp"
#include "support/file_dialog_driver.hpp"
#include "support/stock_plugin.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using kinelab::test::answer_next_file_dialog;
using kinelab_digitize::MainWindow;

// `count` 160 x 120 frames of one colour.
void write_frames(const fs::path& dir, int count, QRgb colour) {
  fs::create_directories(dir);
  for (int k = 0; k < count; ++k) {
    QImage img(160, 120, QImage::Format_RGB888);
    img.fill(colour);
    ASSERT_TRUE(img.save(QString::fromStdString((dir / ("f" + std::to_string(k) + ".png")).string())));
  }
}

kinelab_digitize::DigitizerOptions options(const fs::path& dir, const std::string& out) {
  std::ofstream(dir / "model.yaml") << "name: two\nlandmarks: [hip, knee]\nlinks:\n  - {from: hip, to: knee}\n";
  kinelab_digitize::DigitizerOptions o;
  o.frames = dir / "grey";
  o.model = dir / "model.yaml";
  o.out = dir / out;
  o.fps = 50;
  return o;
}

std::shared_ptr<const kinelab::Points2D> read_csv(const fs::path& file) {
  const auto plugin = kinelab::test::stock_plugin("input_points2d");
  return plugin.run({{"file", file.string()}, {"camera", "cam1"}, {"fps", 50}}, {}).one<kinelab::Points2D>("points");
}

// Opens the dialog with `key` and answers it with `path`.
std::shared_ptr<kinelab::test::FileDialogAnswer> through_dialog(MainWindow& w, Qt::Key key, Qt::KeyboardModifiers mods,
                                                                 const fs::path& path) {
  auto answer = answer_next_file_dialog(QString::fromStdString(path.string()));
  QTest::keyClick(&w, key, mods);
  QApplication::setActiveWindow(&w);  // back from the dialog (Xvfb has no window manager to do it)
  EXPECT_TRUE(answer->unexpected.isEmpty()) << answer->unexpected.join("; ").toStdString();
  return answer;
}

TEST(DigitizeDialogs, OpenFramesOpenPointsForCorrectionAndSaveAsThroughTheDialogs) {
  kinelab::test::TempDir dir;
  write_frames(dir / "grey", 4, qRgb(60, 60, 60));
  write_frames(dir / "green", 4, qRgb(30, 140, 30));

  // A first window places two points: a.csv, the file the second window corrects.
  Eigen::Vector2d hip, knee;
  {
    MainWindow a(options(dir.path(), "a.csv"));
    a.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&a));
    for (auto* p : {&hip, &knee}) {
      const Eigen::Vector2d aim = p == &hip ? Eigen::Vector2d(40, 30) : Eigen::Vector2d(90, 80);
      const QPoint at = a.frame_view()->image_to_widget(aim).toPoint();
      QTest::mouseClick(a.frame_view(), Qt::LeftButton, Qt::NoModifier, at);
      *p = a.frame_view()->widget_to_image(QPointF(at));
    }
  }
  ASSERT_EQ(read_csv(dir / "a.csv")->u(0, 0), hip.x());

  MainWindow w(options(dir.path(), "b.csv"));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  QApplication::setActiveWindow(&w);  // Qt matches the keys only while a window is active

  // File → Open frames: the green folder is shown and is the session's footage.
  auto answer = through_dialog(w, Qt::Key_O, Qt::ControlModifier, dir / "green");
  ASSERT_TRUE(answer->answered) << "no file dialog";
  EXPECT_TRUE(answer->accepted);
  EXPECT_EQ(answer->title.toStdString(), "Open a folder of frames");
  QTest::qWait(50);
  const QImage shot = w.frame_view()->grab().toImage();
  const QColor shown(shot.pixel(w.frame_view()->image_to_widget({150, 110}).toPoint()));  // away from any point
  EXPECT_EQ(shown, QColor(30, 140, 30)) << shown.name().toStdString();
  const std::string session = kinelab::test::read_file(kinelab_digitize::session_file_for(dir / "b.csv"));
  EXPECT_NE(session.find("frames " + (dir / "green").string() + "\n"), std::string::npos) << session;

  // File → Open points for correction: a.csv's points, saved at once into b.csv.
  answer = through_dialog(w, Qt::Key_O, Qt::ControlModifier | Qt::ShiftModifier, dir / "a.csv");
  ASSERT_TRUE(answer->answered && answer->accepted);
  ASSERT_TRUE(w.session().point(0, 1));
  EXPECT_EQ(*w.session().point(0, 0), hip);
  EXPECT_EQ(*w.session().point(0, 1), knee);
  EXPECT_EQ(read_csv(dir / "b.csv")->u(0, 1), knee.x());

  // File → Save points as: c.csv holds the same points.
  answer = through_dialog(w, Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier, dir / "c.csv");
  ASSERT_TRUE(answer->answered && answer->accepted);
  const auto c = read_csv(dir / "c.csv");
  ASSERT_EQ(c->landmarks, (std::vector<std::string>{"hip", "knee"}));
  EXPECT_EQ(c->u(0, 0), hip.x());
  EXPECT_EQ(c->v(0, 0), hip.y());
  EXPECT_EQ(c->v(0, 1), knee.y());
  EXPECT_FALSE(c->has(1, 0));
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // On the stack: destroyed before Qt's statics, which the file dialogs' icons use.
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
