#include "stick_pane.hpp"

#include <algorithm>

#include <QMouseEvent>
#include <QPainter>
#include <QRubberBand>

#include "picking.hpp"

namespace kinelab_view {
namespace {

QPointF qt(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

QColor link_colour(const Link& link) {
  const QColor c(QString::fromStdString(link.colour));
  return c.isValid() ? c : QColor(30, 30, 30);
}

}  // namespace

StickPane::StickPane(const Scene* scene, kinelab::render::Plane plane, QWidget* parent)
    : QWidget(parent), scene_(scene), plane_(plane) {
  setMinimumSize(200, 150);
  setMouseTracking(false);
  setAttribute(Qt::WA_OpaquePaintEvent);
  band_ = new QRubberBand(QRubberBand::Rectangle, this);
}

void StickPane::set_frame(Eigen::Index frame) {
  frame_ = frame;
  update();
}
void StickPane::set_trajectories(bool on) {
  trajectories_ = on;
  update();
}
void StickPane::set_selection(std::vector<std::size_t> links) {
  selection_ = std::move(links);
  update();
}
void StickPane::set_orbit(const Orbit& orbit) {
  orbit_ = orbit;
  update();
  emit orbitChanged();
}
void StickPane::reset_zoom() {
  zoom_.reset();
  update();
  emit zoomChanged();
}
void StickPane::scene_changed() {
  zoom_.reset();
  selection_.clear();
  frame_ = 0;
  update();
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

void StickPane::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  p.setRenderHint(QPainter::Antialiasing);
  const auto vp = viewport();
  const auto& pts = scene_->points;
  const auto line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    if (const auto seg = vp.line(a, b)) p.drawLine(qt(seg->a), qt(seg->b));  // projected, zoomed, clipped
  };
  if (trajectories_) {
    p.setPen(QPen(QColor(150, 185, 235), 1.0));
    for (Eigen::Index l = 0; l < pts.landmark_count(); ++l)
      for (Eigen::Index f = 1; f < pts.frames(); ++f)
        if (pts.has(f - 1, l) && pts.has(f, l)) line(pts.at(f - 1, l), pts.at(f, l));
  }
  if (frame_ >= 0 && frame_ < pts.frames()) {
    for (std::size_t i = 0; i < scene_->links.size(); ++i) {
      const Link& k = scene_->links[i];
      if (!pts.has(frame_, k.from) || !pts.has(frame_, k.to)) continue;
      const bool picked = std::find(selection_.begin(), selection_.end(), i) != selection_.end();
      p.setPen(QPen(picked ? QColor(0, 192, 192) : link_colour(k), picked ? 5.0 : 2.0, Qt::SolidLine, Qt::RoundCap));
      line(pts.at(frame_, k.from), pts.at(frame_, k.to));
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(40, 40, 40));
    for (Eigen::Index l = 0; l < pts.landmark_count(); ++l) {
      if (!pts.has(frame_, l)) continue;
      const Eigen::Vector2d px = vp.to_pixel(pts.at(frame_, l));
      if (px.x() >= 0 && px.y() >= 0 && px.x() <= width() && px.y() <= height()) p.drawEllipse(qt(px), 2.5, 2.5);
    }
  }
  p.setPen(QColor(90, 90, 90));
  p.drawText(QPointF(8, 16), label());
  p.setPen(QColor(200, 200, 200));
  p.setBrush(Qt::NoBrush);
  p.drawRect(rect().adjusted(0, 0, -1, -1));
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
    update();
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
      update();
      emit zoomChanged();
    }
    return;
  }
  if (dragging_) {
    dragging_ = false;
    if (free() && e->pos() != last_) {
      const QPoint d = e->pos() - last_;
      orbit_.drag(d.x(), d.y());
      update();
      emit orbitChanged();
    }
    if ((e->pos() - press_).manhattanLength() <= 2)
      if (const auto link = pick_link(*scene_, frame_, viewport(), {e->pos().x(), e->pos().y()})) emit linkClicked(*link);
  }
}

void StickPane::mouseDoubleClickEvent(QMouseEvent*) { reset_zoom(); }

}  // namespace kinelab_view
