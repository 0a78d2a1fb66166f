#include "main_window.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCursor>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSlider>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include <kinelab/error.hpp>

#include "gray_image.hpp"
#include "kinelab/host/body_model_loader.hpp"
#include "plugin_reader.hpp"

namespace kinelab_digitize {
namespace {

QString text_of(double v, int decimals = 1) { return QString::number(v, 'f', decimals); }

// The points of an opened file laid on the sequence's rows: file row r is source frame
// first_frame + r, sequence row k is frame k (the sequence starts at frame 0).
kinelab::Points2D fit_to_frames(const kinelab::Points2D& file, Eigen::Index frames) {
  kinelab::Points2D p = file;
  p.first_frame = 0;
  p.resize_missing(frames);
  for (Eigen::Index r = 0; r < file.frames(); ++r) {
    const Eigen::Index k = file.first_frame + r;
    if (k >= 0 && k < frames) p.uv_px.row(k) = file.uv_px.row(r);
  }
  return p;
}

}  // namespace

MainWindow::MainWindow(DigitizerOptions options, QWidget* parent) : QMainWindow(parent), options_(std::move(options)) {
  setWindowTitle("kinelab digitize");
  try {
    model_ = kinelab::host::load_body_model(options_.model);
  } catch (const std::exception& e) {
    throw kinelab::Error(std::string("body model: ") + e.what());
  }
  view_ = new FrameView(this);
  setCentralWidget(view_);
  landmarks_ = new QListWidget(this);
  landmarks_->setFocusPolicy(Qt::NoFocus);
  auto* dock = new QDockWidget("Landmarks", this);
  dock->setObjectName("landmarks");
  dock->setWidget(landmarks_);
  dock->setFeatures(QDockWidget::NoDockWidgetFeatures);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setFocusPolicy(Qt::NoFocus);
  status_ = new QLabel(this);
  status_->setObjectName("status");
  statusBar()->addWidget(status_, 1);
  build_actions();
  auto* bottom = new QToolBar("Frames", this);
  bottom->setObjectName("frames");
  bottom->addWidget(new QLabel(" Frame ", this));
  bottom->addWidget(slider_);
  addToolBar(Qt::BottomToolBarArea, bottom);

  open_frames(options_.frames);
  source_ = {sequence_.is_video() ? "video" : "images", std::filesystem::absolute(options_.frames),
             std::filesystem::absolute(options_.model), std::filesystem::absolute(options_.out)};
  open_session();

  connect(view_, &FrameView::clicked, this, [this](double u, double v) { place_at(u, v); });
  connect(view_, &FrameView::point_dragged, this, [this](qlonglong f, qlonglong l, double u, double v) {
    session_->set_point({static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(l)}, {u, v});
    changed();
  });
  connect(view_, &FrameView::cursor_moved, this, [this](double u, double v) {
    cursor_ = Eigen::Vector2d(u, v);
    refresh_status();
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int k) {
    if (k != session_->position().frame) {
      session_->go_to({k, session_->position().landmark});
      refresh();
    }
  });
  connect(landmarks_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row != session_->position().landmark) {
      session_->go_to({session_->position().frame, row});
      refresh();
    }
  });
  resize(1100, 760);
  refresh();
}

MainWindow::~MainWindow() {
  tracker_.cancel();
  tracker_.wait();
}

void MainWindow::open_frames(const std::filesystem::path& frames) {
  sequence_ = read_frames(frames, options_.camera, options_.fps);
  decoder_ = std::make_unique<kinelab::media::FrameDecoder>(sequence_);
  slider_->setRange(0, static_cast<int>(sequence_.frame_count - 1));
  shown_frame_ = decoded_frame_ = -1;
}

void MainWindow::open_session() {
  const auto session_file = session_file_for(options_.out);
  std::error_code ec;
  if (options_.points.empty() && std::filesystem::exists(session_file, ec)) {
    auto loaded = load_session(session_file);
    if (loaded.session.frames() != sequence_.frame_count)
      throw kinelab::Error(session_file.string() + ": the session has " + std::to_string(loaded.session.frames()) +
                           " frames but " + options_.frames.string() + " has " + std::to_string(sequence_.frame_count));
    session_ = std::make_unique<DigitizeSession>(std::move(loaded.session));
    resumed_ = true;
  } else if (!options_.points.empty()) {
    std::error_code same_ec;
    if (std::filesystem::equivalent(options_.points, options_.out, same_ec))
      throw kinelab::Error("--out " + options_.out.string() + " is the file opened with --points: an input is never "
                           "overwritten; name another --out");
    const PointsFormat format = options_.points_format.empty() ? guess_points_format(options_.points)
                                                               : points_format_from_name(options_.points_format);
    if (format == PointsFormat::invalid)
      throw kinelab::Error("--points-format must be points2d, dltdv or deeplabcut, not '" + options_.points_format + "'");
    const auto file = read_points(options_.points, format, options_.camera, sequence_.fps);
    session_ = std::make_unique<DigitizeSession>(fit_to_frames(file, sequence_.frame_count));
    std::int64_t dropped = 0;
    for (Eigen::Index r = 0; r < file.frames(); ++r)
      if (file.first_frame + r >= sequence_.frame_count || file.first_frame + r < 0)
        for (Eigen::Index l = 0; l < file.landmark_count(); ++l) dropped += file.has(r, l) ? 1 : 0;
    if (dropped > 0)
      std::cerr << "kinelab digitize: warning: " << options_.points.string() << ": " << dropped
                << " points are on frames the footage does not have (it has " << sequence_.frame_count
                << "); they are not in " << options_.out.string() << "\n";
  } else {
    session_ = std::make_unique<DigitizeSession>(options_.camera, model_.landmarks, sequence_.frame_count, sequence_.fps);
  }
  landmarks_->clear();
  for (const auto& l : session_->points().landmarks) landmarks_->addItem(QString::fromStdString(l));
  if (!resumed_) changed();  // the files exist from the start
}

void MainWindow::build_actions() {
  auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key, auto slot) {
    auto* a = new QAction(text, this);
    a->setShortcut(key);
    a->setShortcutVisibleInContextMenu(true);
    // The window is the application's only one (its dialogs are modal): application-wide
    // keys work whichever widget has the focus, and also when no window manager makes the
    // window active (Xvfb in the GUI tests).
    a->setShortcutContext(Qt::ApplicationShortcut);
    connect(a, &QAction::triggered, this, slot);
    menu->addAction(a);
    addAction(a);  // the shortcut works wherever the focus is in the window
    return a;
  };
  QMenu* file = menuBar()->addMenu("&File");
  add(file, "Open &frames (folder or video)...", QKeySequence::Open, [this] { open_frames_dialog(); });
  add(file, "Open &points for correction (CSV, DLTdv, DeepLabCut)...", QKeySequence("Ctrl+Shift+O"),
      [this] { open_points_dialog(); });
  // Not QKeySequence::SaveAs: it has no key on a plain X11 desktop (no GNOME/KDE theme).
  add(file, "Save points &as...", QKeySequence("Ctrl+Shift+S"), [this] { save_as_dialog(); });
  file->addSeparator();
  add(file, "&Quit", QKeySequence::Quit, [this] { close(); });

  QMenu* edit = menuBar()->addMenu("&Edit");
  add(edit, "&Undo", QKeySequence::Undo, [this] { if (session_->undo()) changed(); });
  add(edit, "&Redo", QKeySequence("Ctrl+Shift+Z"), [this] { if (session_->redo()) changed(); });
  edit->addSeparator();
  add(edit, "&Skip landmark (leave missing)", QKeySequence("S"), [this] { session_->skip(); changed(); });
  add(edit, "&Accept prediction", QKeySequence("Space"), [this] { accept_prediction(); });
  add(edit, "&Track ahead (NCC)", QKeySequence("T"), [this] { start_tracking(); });
  add(edit, "St&op tracking", QKeySequence("Esc"), [this] { stop_tracking(); });

  QMenu* go = menuBar()->addMenu("&Go");
  add(go, "&Next frame", QKeySequence("Right"), [this] { session_->next_frame(); refresh(); });
  add(go, "&Previous frame", QKeySequence("Left"), [this] { session_->previous_frame(); refresh(); });
  add(go, "Next &landmark", QKeySequence("Down"), [this] { session_->next_landmark(); refresh(); });
  add(go, "Previous l&andmark", QKeySequence("Up"), [this] { session_->previous_landmark(); refresh(); });
  add(go, "&Jump to frame...", QKeySequence("Ctrl+G"), [this] { jump_to_frame(); });

  QMenu* view = menuBar()->addMenu("&View");
  add(view, "Zoom &in", QKeySequence("+"), [this] { view_->zoom_by(1.25); });
  add(view, "Zoom &out", QKeySequence("-"), [this] { view_->zoom_by(0.8); });
  add(view, "&Fit", QKeySequence("0"), [this] { view_->fit(); });
  view->addSeparator();
  add(view, "&Brighter", QKeySequence("B"), [this] { adjust_view(10, 1); });
  add(view, "Dar&ker", QKeySequence("Shift+B"), [this] { adjust_view(-10, 1); });
  add(view, "More &contrast", QKeySequence("C"), [this] { adjust_view(0, 1.1); });
  add(view, "&Less contrast", QKeySequence("Shift+C"), [this] { adjust_view(0, 1 / 1.1); });
  add(view, "&Reset brightness and contrast", QKeySequence("Ctrl+R"), [this] {
    session_->view = {};
    changed();
  });
  view->addSeparator();
  auto* group = new QActionGroup(this);
  QAction* stick = add(view, "Overlay: &stick figure", QKeySequence("F"), [this] {
    overlay_ = OverlayMode::stick_figure;
    refresh();
  });
  QAction* path = add(view, "Overlay: landmark &trajectory (correction)", QKeySequence("J"), [this] {
    overlay_ = OverlayMode::trajectory;
    refresh();
  });
  for (QAction* a : {stick, path}) {
    a->setCheckable(true);
    group->addAction(a);
  }
  stick->setChecked(true);
  view->addSeparator();
  QAction* warp = add(view, "Cursor starts at the &prediction (the paper's)", QKeySequence("K"), [this] {
    cursor_to_prediction_ = !cursor_to_prediction_;
  });
  warp->setCheckable(true);
  warp->setChecked(true);

  QToolBar* bar = addToolBar("Digitize");
  bar->setObjectName("digitize");
  for (QMenu* m : {edit, go}) {
    for (QAction* a : m->actions())
      if (!a->isSeparator()) bar->addAction(a);
    bar->addSeparator();
  }
}

void MainWindow::changed() {
  try {
    write_points_csv(options_.out, session_->points());
    save_session(session_file_for(options_.out), *session_, source_);
    save_error_.clear();
  } catch (const std::exception& e) {
    // The change stays in memory and is written with the next one; the user is told now.
    const bool first = save_error_.isEmpty();
    save_error_ = QString::fromStdString(e.what());
    if (first) QMessageBox::critical(this, "Not saved", "The points could not be saved:\n" + save_error_);
  }
  shown_frame_ = -1;  // brightness or contrast may have changed
  refresh();
}

void MainWindow::adjust_view(double brightness_step, double contrast_factor) {
  session_->view.brightness = std::clamp(session_->view.brightness + brightness_step, -255.0, 255.0);
  session_->view.contrast = std::clamp(session_->view.contrast * contrast_factor, 0.1, 10.0);
  changed();
}

void MainWindow::show_frame_image() {
  const Eigen::Index k = session_->position().frame;
  if (k == shown_frame_) return;
  if (k != decoded_frame_) {
    try {
      frame_rgb_ = decoder_->frame(k);
      frame_error_.clear();
    } catch (const std::exception& e) {
      // A frame that cannot be decoded is shown black; the session goes on.
      frame_rgb_.rgb.assign(frame_rgb_.rgb.size(), 0);
      frame_error_ = QString::fromStdString(e.what());
    }
    decoded_frame_ = k;
  }
  // Brightness and contrast on the picture only: v' = (v − 128)·contrast + 128 + brightness.
  std::array<std::uint8_t, 256> lut{};
  for (int v = 0; v < 256; ++v)
    lut[static_cast<std::size_t>(v)] = static_cast<std::uint8_t>(std::clamp(
        std::lround((v - 128) * session_->view.contrast + 128 + session_->view.brightness), 0L, 255L));
  QImage image(frame_rgb_.width_px, frame_rgb_.height_px, QImage::Format_RGB888);
  for (int y = 0; y < frame_rgb_.height_px; ++y) {
    std::uint8_t* row = image.scanLine(y);
    const std::uint8_t* src = frame_rgb_.pixel(0, y);
    for (int i = 0; i < frame_rgb_.width_px * 3; ++i) row[i] = lut[src[i]];
  }
  view_->set_image(std::move(image));
  shown_frame_ = k;
}

void MainWindow::refresh() {
  const Position at = session_->position();
  show_frame_image();
  const QSignalBlocker a(slider_), b(landmarks_);
  slider_->setValue(static_cast<int>(at.frame));
  landmarks_->setCurrentRow(static_cast<int>(at.landmark));
  const auto prediction = session_->prediction();
  view_->set_overlay(&session_->points(), &model_, at.frame, at.landmark, prediction, overlay_);
  // As in the paper, the cursor starts where the landmark is expected: moved there once
  // each time the session comes to a landmark with no point yet (only while the window
  // is shown, and never during a drag).
  if (cursor_to_prediction_ && prediction && !session_->current_point() && !(at == cursor_placed_for_) &&
      view_->isVisible() && QApplication::mouseButtons() == Qt::NoButton) {
    QCursor::setPos(view_->mapToGlobal(view_->image_to_widget(*prediction).toPoint()));
    cursor_placed_for_ = at;
  }
  refresh_status();
}

void MainWindow::go_to_frame(Eigen::Index k) {
  session_->go_to({k, session_->position().landmark});
  refresh();
}

void MainWindow::zoom_on_current(double factor) {
  const auto at = session_->current_point() ? session_->current_point() : session_->prediction();
  view_->zoom_on(at.value_or(Eigen::Vector2d(sequence_.width_px / 2.0, sequence_.height_px / 2.0)), factor);
}

QString MainWindow::status_text() const { return status_->text(); }

void MainWindow::refresh_status() {
  const Position at = session_->position();
  QString s = QString("Frame %1 / %2   Landmark %3 (%4 / %5)")
                  .arg(at.frame + 1)
                  .arg(session_->frames())
                  .arg(QString::fromStdString(session_->points().landmarks[static_cast<std::size_t>(at.landmark)]))
                  .arg(at.landmark + 1)
                  .arg(session_->landmarks());
  // The distance from the previous frame's point: to the point placed here, else to the cursor.
  const auto here = session_->current_point();
  const std::optional<Eigen::Vector2d> to = here ? here : cursor_;
  const auto d = to ? session_->distance_from_previous(*to) : std::nullopt;
  s += QString("   Distance from previous frame: %1").arg(d ? text_of(*d) + " px" : QString("-"));
  if (const auto p = session_->prediction()) s += QString("   Prediction (%1, %2)").arg(text_of(p->x())).arg(text_of(p->y()));
  if (here) s += QString("   Point (%1, %2)").arg(text_of(here->x())).arg(text_of(here->y()));
  if (!tracking_text_.isEmpty()) s += "   Tracking: " + tracking_text_;
  if (!frame_error_.isEmpty()) s += "   FRAME NOT DECODED: " + frame_error_;
  if (!save_error_.isEmpty()) s += "   NOT SAVED: " + save_error_;
  status_->setText(s);
}

void MainWindow::place_at(double u, double v) {
  if (u < -0.5 || v < -0.5 || u > sequence_.width_px - 0.5 || v > sequence_.height_px - 0.5) return;  // off the image
  session_->place({u, v});
  changed();
}

void MainWindow::accept_prediction() {
  if (const auto p = session_->prediction()) {
    session_->place(*p);
    changed();
  }
}

void MainWindow::jump_to_frame() {
  bool ok = false;
  const int k = QInputDialog::getInt(this, "Jump to frame", "Frame (1 to " + QString::number(session_->frames()) + "):",
                                     static_cast<int>(session_->position().frame + 1), 1,
                                     static_cast<int>(session_->frames()), 1, &ok);
  if (ok) {
    session_->go_to({k - 1, session_->position().landmark});
    refresh();
  }
}

void MainWindow::start_tracking() {
  const Position at = session_->position();
  if (!session_->current_point()) {
    tracking_text_ = "place the landmark in this frame first";
    refresh_status();
    return;
  }
  TrackRequest request;
  request.start_frame = at.frame;
  request.u = session_->points().uv_px.col(2 * at.landmark);
  request.v = session_->points().uv_px.col(2 * at.landmark + 1);
  // The worker decodes with its own decoder (a decoder is not shared between threads).
  auto decoder = std::make_shared<kinelab::media::FrameDecoder>(sequence_);
  const Eigen::Index landmark = at.landmark;
  tracking_text_ = "running";
  refresh_status();
  tracker_.start(
      std::move(request), [decoder](Eigen::Index k) { return to_gray(decoder->frame(k)); },
      [this, landmark](const TrackStep& step) {
        QMetaObject::invokeMethod(this, [this, landmark, step] {
          if (landmark >= session_->landmarks() || step.frame >= session_->frames()) return;  // another file opened
          session_->set_point({step.frame, landmark}, step.uv);
          tracking_text_ = QString("frame %1, confidence %2").arg(step.frame + 1).arg(text_of(step.confidence, 2));
          changed();
        }, Qt::QueuedConnection);
      },
      [this](const TrackOutcome& outcome) {
        QMetaObject::invokeMethod(this, [this, outcome] {
          tracking_text_ = QString("stopped: %1").arg(to_text(outcome.end));
          if (outcome.end == TrackEnd::low_confidence)
            tracking_text_ += QString(" (%1 at frame %2): check and correct").arg(text_of(outcome.confidence, 2)).arg(outcome.frame + 1);
          if (!outcome.message.empty()) tracking_text_ += " " + QString::fromStdString(outcome.message);
          refresh_status();
        }, Qt::QueuedConnection);
      });
}

void MainWindow::stop_tracking() { tracker_.cancel(); }

void MainWindow::open_frames_dialog() {
  // Qt's own dialogs on every desktop (the ones the GUI tests drive), not the platform's.
  const QString folder = QFileDialog::getExistingDirectory(this, "Open a folder of frames", QString(),
                                                           QFileDialog::ShowDirsOnly | QFileDialog::DontUseNativeDialog);
  if (folder.isEmpty()) return;
  try {
    const auto previous = sequence_.frame_count;
    open_frames(folder.toStdString());
    if (sequence_.frame_count != previous)
      QMessageBox::warning(this, "Frames", "The new frames number " + QString::number(sequence_.frame_count) +
                                               ", the session " + QString::number(session_->frames()) + ".");
    options_.frames = folder.toStdString();
    source_.frames = std::filesystem::absolute(options_.frames);
    changed();
  } catch (const std::exception& e) {
    QMessageBox::critical(this, "Open frames", e.what());
  }
}

void MainWindow::open_points_dialog() {
  const QString file = QFileDialog::getOpenFileName(this, "Open points for correction", QString(),
                                                    "2D points (*.csv);;All files (*)", nullptr,
                                                    QFileDialog::DontUseNativeDialog);
  if (file.isEmpty()) return;
  tracker_.cancel();
  tracker_.wait();
  try {
    const auto points = read_points(file.toStdString(), guess_points_format(file.toStdString()), options_.camera,
                                    sequence_.fps);
    session_ = std::make_unique<DigitizeSession>(fit_to_frames(points, sequence_.frame_count));
    landmarks_->clear();
    for (const auto& l : session_->points().landmarks) landmarks_->addItem(QString::fromStdString(l));
    changed();
  } catch (const std::exception& e) {
    QMessageBox::critical(this, "Open points", e.what());
  }
}

void MainWindow::save_as_dialog() {
  const QString file = QFileDialog::getSaveFileName(this, "Save points as", QString::fromStdString(options_.out.string()),
                                                    "2D points (*.csv)", nullptr, QFileDialog::DontUseNativeDialog);
  if (file.isEmpty()) return;
  options_.out = file.toStdString();
  source_.points_csv = std::filesystem::absolute(options_.out);
  changed();
}

}  // namespace kinelab_digitize
