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
#include <QMessageBox>
#include <QStringList>
#include <QPushButton>
#include <QTest>
#include <QTimer>

namespace kinelab::test {

/// What became of the dialog.
struct FileDialogAnswer {
  bool answered = false;   ///< a file dialog appeared and the path was typed into it
  bool accepted = false;   ///< it closed on the accept button (false: it stayed open and was rejected)
  QString title;           ///< its window title
  /// Dialogs nobody expected that opened over the file dialog once the accept button was
  /// clicked (Qt's "file not found", an error box of the tool), each "title: text"; the
  /// driver closed them, so a test fails on this instead of waiting on them forever.
  QStringList unexpected;
};

/// Answers the next QFileDialog within `tries` × 50 ms. Call just before the key or action
/// that opens it (which returns when the dialog has closed).
/// A visible file dialog among the top-level widgets, or nullptr: the one a window opened
/// even when it is not (yet) the active modal widget.
inline QFileDialog* visible_file_dialog() {
  for (QWidget* w : QApplication::topLevelWidgets())
    if (auto* d = qobject_cast<QFileDialog*>(w); d && d->isVisible()) return d;
  return nullptr;
}

inline std::shared_ptr<FileDialogAnswer> answer_next_file_dialog(const QString& path, int tries = 100) {
  auto answer = std::make_shared<FileDialogAnswer>();
  struct Poll {
    static void at(const QString& path, const std::shared_ptr<FileDialogAnswer>& answer, int left) {
      QTimer::singleShot(50, [=] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog || !dialog->isVisible()) dialog = visible_file_dialog();
        if (!dialog) {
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
        // Anything modal that opens over the dialog from the click is recorded and closed.
        QTimer watchdog;
        watchdog.setInterval(100);
        QObject::connect(&watchdog, &QTimer::timeout, [=] {
          QWidget* modal = QApplication::activeModalWidget();
          if (!modal || modal == dialog) return;
          const auto* box = qobject_cast<QMessageBox*>(modal);
          answer->unexpected << modal->windowTitle() + ": " + (box ? box->text() : QString("(a dialog)"));
          if (auto* d = qobject_cast<QDialog*>(modal)) d->reject();
          else modal->close();
        });
        watchdog.start();
        if (accept && accept->isEnabled()) QTest::mouseClick(accept, Qt::LeftButton);
        watchdog.stop();
        answer->accepted = !dialog->isVisible();
        if (!answer->accepted) dialog->reject();  // never leave the test waiting on a dialog
      });
    }
  };
  Poll::at(path, answer, tries);
  return answer;
}

}  // namespace kinelab::test
