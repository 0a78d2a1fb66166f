#pragma once
// What the viewer's GUI tests share: the QApplication, a window shown and made active, and a
// run folder made once per suite (configs/hurdling.yaml without its render stages,
// tests/support/stock_config.*, run by the CLI).
#include <filesystem>
#include <string>

#include <QApplication>
#include <QTest>

#include <gtest/gtest.h>

#include "main_window.hpp"
#include "support/stock_config.hpp"
#include "support/test_support.hpp"

namespace kinelab_view_test {

// The test's main may make the QApplication on its stack (then it goes before Qt's own statics
// at exit: a test that opened a QFileDialog needs that); else one is made here, kept to exit.
inline void app() {
  if (QApplication::instance()) return;
  static int argc = 1;
  static char name[] = "view_gui_test";
  static char* argv[] = {name, nullptr};
  static QApplication a(argc, argv);
}

// Shown and made the active window: Qt matches shortcuts only in the active window, and
// Xvfb has no window manager to activate it.
inline bool show_active(kinelab_view::MainWindow& w) {
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return false;
  QApplication::setActiveWindow(&w);
  return QApplication::activeWindow() == &w;
}

/// A suite on one run folder of the stock analysis.
class RunFolderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new kinelab::test::TempDir();
    const auto run = kinelab::test::run_kinelab({"run", kinelab::test::write_stock_analysis_config(dir_->path()).string(),
                                                 "--out", (dir_->path() / "run").string()});
    errors_ = run.exit_code == 0 ? "" : "kinelab run failed: " + run.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    app();
    ASSERT_EQ(errors_, "");
  }
  static std::filesystem::path run_dir() { return dir_->path() / "run"; }

  static inline kinelab::test::TempDir* dir_ = nullptr;
  static inline std::string errors_;
};

}  // namespace kinelab_view_test
