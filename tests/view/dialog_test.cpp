// The viewer's File menu through its real dialogs (Qt's own, DontUseNativeDialog), driven with
// QTest: the keys open the dialog, the path is typed into its file name field and Return
// accepts it. A points file and a run folder open (their points shown), and the view saves as
// PNG and SVG (the files written with the window's four-pane picture).
#include <filesystem>
#include <string>

#include <QImage>
#include <QTest>

#include <gtest/gtest.h>

#include "main_window.hpp"
#include "run_folder_fixture.hpp"
#include "stick_pane.hpp"
#include "support/file_dialog_driver.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using kinelab::test::answer_next_file_dialog;
using kinelab_view::MainWindow;
using ViewDialogs = kinelab_view_test::RunFolderTest;

QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

// Opens the dialog with `key` and answers it with `path`; the window is made active again
// afterwards (without a window manager nothing gives it back the focus the dialog took).
std::shared_ptr<kinelab::test::FileDialogAnswer> through_dialog(MainWindow& w, int key, Qt::KeyboardModifiers mods,
                                                                 const fs::path& path) {
  auto answer = answer_next_file_dialog(q(path));
  QTest::keyClick(&w, static_cast<Qt::Key>(key), mods);
  EXPECT_TRUE(kinelab_view_test::show_active(w));
  EXPECT_TRUE(answer->unexpected.isEmpty()) << answer->unexpected.join("; ").toStdString();
  return answer;
}

TEST_F(ViewDialogs, OpenAPointsFileAndARunFolderThenSaveAsPngAndSvgThroughTheDialogs) {
  MainWindow w;
  ASSERT_TRUE(kinelab_view_test::show_active(w));
  EXPECT_EQ(w.scene().points.frames(), 0) << "nothing open yet";

  auto answer = through_dialog(w, Qt::Key_O, Qt::ControlModifier | Qt::ShiftModifier,  // Open points file…
                               run_dir() / "points3d.csv");
  ASSERT_TRUE(answer->answered) << "no file dialog";
  EXPECT_TRUE(answer->accepted);
  EXPECT_EQ(answer->title.toStdString(), "Open points file");
  EXPECT_EQ(fs::path(w.scene().source), run_dir() / "points3d.csv");
  const auto frames = w.scene().points.frames();
  EXPECT_GT(frames, 100) << "the file's points";
  EXPECT_FALSE(w.scene().model) << "a file alone, no model";

  answer = through_dialog(w, Qt::Key_O, Qt::ControlModifier, run_dir());  // Open run folder…
  ASSERT_TRUE(answer->answered && answer->accepted);
  EXPECT_EQ(answer->title.toStdString(), "Open run folder");
  EXPECT_EQ(w.scene().points.frames(), frames);
  EXPECT_TRUE(w.scene().model) << "the run's model (run.json)";
  EXPECT_FALSE(w.scene().events.events.empty()) << "the run's events.csv";

  const fs::path png = dir_->path() / "dialog view.png", svg = dir_->path() / "dialog view.svg";
  answer = through_dialog(w, Qt::Key_S, Qt::ControlModifier, png);  // Save view as PNG…
  ASSERT_TRUE(answer->answered && answer->accepted);
  ASSERT_TRUE(fs::exists(png));
  // The window's picture: the same as save_view writes for the window's state.
  const fs::path direct = dir_->path() / "direct.png";
  w.save_view(direct);
  const QImage a(q(png)), b(q(direct));
  ASSERT_FALSE(a.isNull());
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "the dialog's file is the window's picture";
  EXPECT_EQ(a.width(), w.pane(3)->geometry().right() + 1) << "four panes: the grid's width";

  answer = through_dialog(w, Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier, svg);  // Save view as SVG…
  ASSERT_TRUE(answer->answered && answer->accepted);
  const std::string text = kinelab::test::read_file(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("polyline"), std::string::npos) << "vector lines";
  EXPECT_NE(text.find("Sagittal plane"), std::string::npos) << "the four panes' titles";
}

}  // namespace
