#pragma once
// Answers the next file dialog of a Qt window the way a user does, for the GUI tests: it waits
// (from a timer, inside the dialog's own event loop) until QApplication::activeModalWidget() is
// a QFileDialog (the widget dialog: the tools open theirs with DontUseNativeDialog), types the
// path into its file name line edit and clicks its accept button (Open, Save). Header-only: it
// needs Qt Widgets and QTest, which kinelab_test_support does not link.
#include <memory>

#include <QAbstractItemView>
#include <QApplication>
#include <QCompleter>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QTest>
#include <QTimer>

namespace kinelab::test {

/// What became of the dialog.
struct FileDialogAnswer {
  bool answered = false;   ///< a file dialog appeared and the path was typed into it
  bool accepted = false;   ///< it closed on the accept button (false: it stayed open and was rejected)
  QString title;           ///< its window title
};

/// Answers the next QFileDialog within `tries` × 50 ms. Call just before the key or action
/// that opens it (which returns when the dialog has closed).
inline std::shared_ptr<FileDialogAnswer> answer_next_file_dialog(const QString& path, int tries = 100) {
  auto answer = std::make_shared<FileDialogAnswer>();
  struct Poll {
    static void at(const QString& path, const std::shared_ptr<FileDialogAnswer>& answer, int left) {
      QTimer::singleShot(50, [=] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog || !dialog->isVisible()) {
          if (left > 0) at(path, answer, left - 1);
          return;
        }
        auto* edit = dialog->findChild<QLineEdit*>("fileNameEdit");
        if (!edit) {
          dialog->reject();
          return;
        }
        answer->title = dialog->windowTitle();
        // Active and focused as under a window manager (Xvfb has none), and settled: the
        // dialog fills its field from its folder once that has loaded.
        QApplication::setActiveWindow(dialog);
        edit->setFocus();
        QTest::qWait(200);
        edit->selectAll();
        QTest::keyClick(edit, Qt::Key_Delete);
        QTest::keyClicks(edit, path);
        if (edit->completer() && edit->completer()->popup()) edit->completer()->popup()->hide();
        answer->answered = true;
        // The dialog's accept button (Open / Save / Choose), as a user clicks it after typing.
        auto* buttons = dialog->findChild<QDialogButtonBox*>("buttonBox");
        QPushButton* accept = nullptr;
        if (buttons)
          for (auto* b : buttons->buttons())
            if (buttons->buttonRole(b) == QDialogButtonBox::AcceptRole) accept = qobject_cast<QPushButton*>(b);
        if (accept && accept->isEnabled()) QTest::mouseClick(accept, Qt::LeftButton);
        answer->accepted = !dialog->isVisible();
        if (!answer->accepted) dialog->reject();  // never leave the test waiting on a dialog
      });
    }
  };
  Poll::at(path, answer, tries);
  return answer;
}

}  // namespace kinelab::test
