#include "stick_pane.hpp"

#include <algorithm>

#include <QMouseEvent>
#include <QRubberBand>

#include "pane_item.hpp"
#include "picking.hpp"
#include "raster_painter.hpp"

namespace kinelab_view {

StickPane::StickPane(const Scene* scene, kinelab::render::Plane plane, QWidget* parent)
    : ImageSurface(parent), scene_(scene), plane_(plane), item_(vtkSmartPointer<PaneItem>::New()) {
  setMinimumSize(200, 150);
  setMouseTracking(false);
  band_ = new QRubberBand(QRubberBand::Rectangle, this);
}

StickPane::~StickPane() = default;

void StickPane::set_frame(Eigen::Index frame) {
  frame_ = frame;
  invalidate();
}
void StickPane::set_trajectories(bool on) {
  trajectories_ = on;
  invalidate();
}
void StickPane::set_selection(std::vector<std::size_t> links) {
  selection_ = std::move(links);
  invalidate();
}
void StickPane::set_orbit(const Orbit& orbit) {
  orbit_ = orbit;
  invalidate();
  emit orbitChanged();
}
void StickPane::reset_zoom() {
  zoom_.reset();
  invalidate();
  emit zoomChanged();
}
void StickPane::scene_changed() {
  zoom_.reset();
  selection_.clear();
  frame_ = 0;
  invalidate();
}

kinelab::render::View StickPane::view() const {
  return free() ? orbit_.view() : kinelab::render::plane_view(plane_);
}

kinelab::render::Zoom StickPane::zoom() const {
  if (zoom_) return *zoom_;
  if (empty()) return {Eigen::Vector3d::Zero(), 1.0};  // nothing open: any zoom draws nothing
  return fit_zoom(scene_->points, view(), {std::max(1, width()), std::max(1, height())});
}

bool StickPane::empty() const {
  const auto& pts = scene_->points;
  for (Eigen::Index f = 0; f < pts.frames(); ++f)
    for (Eigen::Index l = 0; l < pts.landmark_count(); ++l)
      if (pts.has(f, l)) return false;
  return true;
}

kinelab::render::Viewport StickPane::viewport() const {
  return kinelab::render::Viewport(view(), zoom(), {std::max(1, width()), std::max(1, height())});
}

QString StickPane::label() const {
  if (!free()) return QString::fromUtf8(kinelab::render::plane_name(plane_).data());
  return QString::fromUtf8("free: \u03c6 = %1\u00b0, \u03b8 = %2\u00b0")
      .arg(orbit_.phi_deg, 0, 'f', 1)
      .arg(orbit_.theta_deg, 0, 'f', 1);
}

const kinelab_draw::RgbImage& StickPane::paint_picture(int width_px, int height_px) {
  if (!painter_ || painter_->image().width_px != width_px || painter_->image().height_px != height_px) {
    item_->set_size(width_px, height_px);
    painter_ = std::make_unique<kinelab_draw::RasterPainter>(item_, width_px, height_px);
  }
  fill_pane_content(*scene_, viewport(), frame_, trajectories_, selection_, item_->content);
  item_->label = label().toStdString();
  painter_->render();
  return painter_->image();
}

void StickPane::mousePressEvent(QMouseEvent* e) {
  press_ = last_ = e->pos();
  banding_ = e->button() == Qt::RightButton || (e->button() == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier));
  dragging_ = !banding_ && e->button() == Qt::LeftButton;
  if (banding_) {
    band_->setGeometry(QRect(press_, QSize()));
    band_->show();
  }
}

void StickPane::mouseMoveEvent(QMouseEvent* e) {
  if (banding_) {
    band_->setGeometry(QRect(press_, e->pos()).normalized());
  } else if (dragging_ && free()) {
    const QPoint d = e->pos() - last_;
    orbit_.drag(d.x(), d.y());
    invalidate();
    emit orbitChanged();
  }
  last_ = e->pos();
}

void StickPane::mouseReleaseEvent(QMouseEvent* e) {
  if (banding_) {
    band_->hide();
    banding_ = false;
    const auto current = zoom();
    if (const auto z = zoom_to_rect(viewport(), current, {press_.x(), press_.y()}, {e->pos().x(), e->pos().y()})) {
      zoom_ = *z;
      invalidate();
      emit zoomChanged();
    }
    return;
  }
  if (dragging_) {
    dragging_ = false;
    if (free() && e->pos() != last_) {
      const QPoint d = e->pos() - last_;
      orbit_.drag(d.x(), d.y());
      invalidate();
      emit orbitChanged();
    }
    if ((e->pos() - press_).manhattanLength() <= 2)
      if (const auto link = pick_link(*scene_, frame_, viewport(), {e->pos().x(), e->pos().y()})) emit linkClicked(*link);
  }
}

void StickPane::mouseDoubleClickEvent(QMouseEvent*) { reset_zoom(); }

}  // namespace kinelab_view
