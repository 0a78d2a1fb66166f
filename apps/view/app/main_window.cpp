#include "main_window.hpp"

#include <QAction>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <kinelab/error.hpp>

#include "event_slider.hpp"
#include "link_angle.hpp"
#include "picture_saver.hpp"
#include "scene_loader.hpp"
#include "stick_pane.hpp"

namespace kinelab_view {

using kinelab::render::Plane;

MainWindow::MainWindow() {
  auto* central = new QWidget(this);
  auto* column = new QVBoxLayout(central);
  grid_ = new QWidget(central);
  auto* grid = new QGridLayout(grid_);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(2);
  const Plane planes[4] = {Plane::sagittal, Plane::frontal, Plane::transverse, Plane::invalid};
  for (int i = 0; i < 4; ++i) {
    panes_[i] = new StickPane(&scene_, planes[i], grid_);
    grid->addWidget(panes_[i], i / 2, i % 2);
    connect(panes_[i], &StickPane::linkClicked, this, &MainWindow::pick);
  }
  connect(panes_[3], &StickPane::orbitChanged, this, [this] { view_label_->setText(view_text()); });
  column->addWidget(grid_, 1);

  auto* controls = new QHBoxLayout;
  slider_ = new EventSlider(central);
  time_label_ = new QLabel(central);
  time_label_->setMinimumWidth(190);
  controls->addWidget(slider_, 1);
  controls->addWidget(time_label_);
  column->addLayout(controls);
  setCentralWidget(central);

  view_label_ = new QLabel(this);
  angle_label_ = new QLabel(tr("Click two links to see their angle"), this);
  statusBar()->addWidget(view_label_);
  statusBar()->addPermanentWidget(angle_label_);
  connect(slider_, &QSlider::valueChanged, this, [this](int f) {
    if (clock_ && f != clock_->frame()) {
      clock_->seek(f);
      show_frame(clock_->frame());
    }
  });

  timer_ = new QTimer(this);
  timer_->setInterval(15);  // about 60 Hz
  connect(timer_, &QTimer::timeout, this, &MainWindow::tick);
  build_menus();
  setWindowTitle("kinelab view");
  resize(1100, 800);
  setEnabled(true);
}

void MainWindow::build_menus() {
  auto* file = menuBar()->addMenu(tr("&File"));
  auto* open_folder = file->addAction(tr("&Open run folder\u2026"), this, [this] { open_dialog(true); });
  open_folder->setShortcut(QKeySequence::Open);
  auto* open_file = file->addAction(tr("Open points &file\u2026"), this, [this] { open_dialog(false); });
  open_file->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  auto* save_png = file->addAction(tr("&Save view as PNG\u2026"), this, [this] { save_dialog(false); });
  save_png->setShortcut(QKeySequence::Save);
  auto* save_svg = file->addAction(tr("Save view as S&VG\u2026"), this, [this] { save_dialog(true); });
  save_svg->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

  auto* view = menuBar()->addMenu(tr("&View"));
  four_ = view->addAction(tr("&Four panes"), this, [this](bool on) { set_four_panes(on); });
  four_->setCheckable(true);
  four_->setChecked(true);
  four_->setShortcut(QKeySequence(Qt::Key_F4));
  traj_ = view->addAction(tr("&Trajectories"), this, [this](bool on) { set_trajectories(on); });
  traj_->setCheckable(true);
  traj_->setShortcut(QKeySequence(Qt::Key_T));
  auto* reset = view->addAction(tr("&Reset zoom"), this, [this] {
    for (auto* p : panes_) p->reset_zoom();
  });
  reset->setShortcut(QKeySequence(Qt::Key_0));
  auto* front = view->addAction(tr("Free view from the &side"), this, [this] { panes_[3]->set_orbit({}); });
  front->setShortcut(QKeySequence(Qt::Key_S));
  auto* clear = view->addAction(tr("&Clear picked links"), this, [this] {
    picked_.clear();
    for (auto* p : panes_) p->set_selection({});
    update_angle();
  });
  clear->setShortcut(QKeySequence(Qt::Key_Escape));

  auto* play = menuBar()->addMenu(tr("&Playback"));
  play_ = play->addAction(tr("&Play/Pause"), this, [this] {
    if (!clock_) return;
    clock_->toggle();
    if (clock_->playing()) {
      elapsed_.start();
      timer_->start();
    } else {
      timer_->stop();
    }
  });
  play_->setShortcut(QKeySequence(Qt::Key_Space));
  auto* next = play->addAction(tr("Step &forward"), this, [this] {
    if (!clock_) return;
    clock_->step(1);
    timer_->stop();
    show_frame(clock_->frame());
  });
  next->setShortcut(QKeySequence(Qt::Key_Right));
  auto* prev = play->addAction(tr("Step &back"), this, [this] {
    if (!clock_) return;
    clock_->step(-1);
    timer_->stop();
    show_frame(clock_->frame());
  });
  prev->setShortcut(QKeySequence(Qt::Key_Left));
  auto* first = play->addAction(tr("F&irst frame"), this, [this] {
    if (!clock_) return;
    clock_->seek(0);
    show_frame(0);
  });
  first->setShortcut(QKeySequence(Qt::Key_Home));
  auto* last = play->addAction(tr("&Last frame"), this, [this] {
    if (!clock_) return;
    clock_->seek(clock_->frames() - 1);
    show_frame(clock_->frame());
  });
  last->setShortcut(QKeySequence(Qt::Key_End));

  auto* bar = addToolBar(tr("Main"));
  bar->setObjectName("main_toolbar");
  for (QAction* a : {open_folder, save_png, save_svg}) bar->addAction(a);
  bar->addSeparator();
  for (QAction* a : {prev, play_, next}) bar->addAction(a);
  bar->addSeparator();
  for (QAction* a : {four_, traj_, reset}) bar->addAction(a);
}

void MainWindow::open_target(const std::filesystem::path& target, const std::filesystem::path& model) {
  show_scene(load_scene(target, model));
}

void MainWindow::show_scene(Scene loaded) {
  timer_->stop();
  scene_ = std::move(loaded);
  clock_ = std::make_unique<PlaybackClock>(scene_.points.frames(), scene_.points.fps);
  picked_.clear();
  angle_deg_.reset();
  for (auto* p : panes_) p->scene_changed();
  slider_->blockSignals(true);
  slider_->setRange(0, static_cast<int>(scene_.points.frames() - 1));
  slider_->setValue(0);
  slider_->blockSignals(false);
  slider_->set_events(scene_.points, scene_.events);
  setWindowTitle(QString::fromStdString(scene_.title) + " \u2014 kinelab view");
  if (!scene_.model) statusBar()->showMessage(tr("No body model: landmarks only (give --model to draw the links)"), 8000);
  view_label_->setText(view_text());
  show_frame(0);
  update_angle();
}

void MainWindow::set_four_panes(bool four) {
  for (int i = 0; i < 3; ++i) panes_[i]->setVisible(four);
  if (four_->isChecked() != four) four_->setChecked(four);
}

void MainWindow::set_trajectories(bool on) {
  for (auto* p : panes_) p->set_trajectories(on);
  if (traj_->isChecked() != on) traj_->setChecked(on);
}

void MainWindow::show_frame(Eigen::Index frame) {
  for (auto* p : panes_) p->set_frame(frame);
  if (slider_->value() != frame) {
    slider_->blockSignals(true);
    slider_->setValue(static_cast<int>(frame));
    slider_->blockSignals(false);
  }
  time_label_->setText(QString("frame %1 (%2 of %3), %4 s")
                           .arg(scene_.points.first_frame + frame)
                           .arg(frame + 1)
                           .arg(scene_.points.frames())
                           .arg(scene_.points.time_s(frame), 0, 'f', 3));
  update_angle();
}

void MainWindow::tick() {
  const double dt = static_cast<double>(elapsed_.nsecsElapsed()) * 1e-9;
  elapsed_.restart();
  if (clock_->advance(dt)) show_frame(clock_->frame());
}

void MainWindow::pick(std::size_t link) {
  if (std::find(picked_.begin(), picked_.end(), link) == picked_.end()) {
    if (picked_.size() == 2) picked_.erase(picked_.begin());
    picked_.push_back(link);
  }
  for (auto* p : panes_) p->set_selection(picked_);
  update_angle();
}

void MainWindow::update_angle() {
  angle_deg_.reset();
  if (!clock_ || picked_.size() < 2) {
    angle_label_->setText(picked_.empty() ? tr("Click two links to see their angle")
                                          : tr("Picked %1; click a second link")
                                                .arg(QString::fromStdString(Scene::link_name(scene_.links[picked_[0]]))));
    return;
  }
  angle_deg_ = link_angle_deg(scene_.points, clock_->frame(), scene_.links[picked_[0]], scene_.links[picked_[1]]);
  angle_label_->setText(angle_text());
}

QString MainWindow::angle_text() const {
  if (picked_.size() < 2) return {};
  const QString names = QString::fromStdString(Scene::link_name(scene_.links[picked_[0]]) + " \u2220 " +
                                               Scene::link_name(scene_.links[picked_[1]]));
  return angle_deg_ ? QString::fromUtf8("%1 = %2\u00b0").arg(names).arg(*angle_deg_, 0, 'f', 2)
                    : names + tr(" = (undefined in this frame)");
}

QString MainWindow::view_text() const { return panes_[3]->label(); }

void MainWindow::save_view(const std::filesystem::path& file) {
  if (!clock_) throw kinelab::Error("nothing is open to save");
  save_view_picture(scene_, saved_view(), file);
}

SavedView MainWindow::saved_view() const {
  const StickPane* p = panes_[3];
  SavedView saved;
  saved.view = p->view();
  saved.zoom = p->zoom();
  saved.frame = clock_ ? clock_->frame() : 0;
  saved.width_px = p->width();
  saved.height_px = p->height();
  saved.four_panes = four_->isChecked();
  if (saved.four_panes) {  // the picture is the grid of the four panes
    saved.width_px = grid_->width();
    saved.height_px = grid_->height();
  }
  for (int k = 0; k < 4; ++k) saved.pane_zooms[static_cast<std::size_t>(k)] = panes_[k]->zoom();
  saved.trajectories = traj_->isChecked();
  for (const auto i : picked_) saved.highlight.emplace_back(scene_.links[i].from_name, scene_.links[i].to_name);
  return saved;
}

void MainWindow::open_dialog(bool folder) {
  // Qt's own dialog on every desktop (the same one the GUI tests drive), not the platform's.
  const QString chosen =
      folder ? QFileDialog::getExistingDirectory(this, tr("Open run folder"), {},
                                                 QFileDialog::ShowDirsOnly | QFileDialog::DontUseNativeDialog)
             : QFileDialog::getOpenFileName(this, tr("Open points file"), {},
                                            tr("3D points (*.csv *.c3d);;All files (*)"), nullptr,
                                            QFileDialog::DontUseNativeDialog);
  if (chosen.isEmpty()) return;
  try {
    open_target(chosen.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot open"), QString::fromStdString(e.what()));
  }
}

void MainWindow::save_dialog(bool svg) {
  const QString chosen = QFileDialog::getSaveFileName(this, svg ? tr("Save view as SVG") : tr("Save view as PNG"),
                                                      svg ? "view.svg" : "view.png",
                                                      svg ? tr("SVG (*.svg)") : tr("PNG (*.png)"), nullptr,
                                                      QFileDialog::DontUseNativeDialog);
  if (chosen.isEmpty()) return;
  try {
    save_view(chosen.toStdString());
    statusBar()->showMessage(tr("Saved %1").arg(chosen), 5000);
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot save"), QString::fromStdString(e.what()));
  }
}

}  // namespace kinelab_view

namespace kinelab_view {

void MainWindow::show_frame_of_clock(Eigen::Index frame) {
  if (!clock_) return;
  clock_->seek(frame);
  show_frame(clock_->frame());
}

void MainWindow::pick_by_names(const std::string& pair) {
  std::pair<std::size_t, std::size_t> links;
  try {
    links = links_by_names(scene_, pair);
  } catch (const std::invalid_argument& e) {
    throw kinelab::Error(e.what());
  }
  picked_.clear();
  pick(links.first);
  pick(links.second);
}

}  // namespace kinelab_view
