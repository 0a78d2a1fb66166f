#include "frame_view.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <QColor>
#include <QMouseEvent>
#include <QWheelEvent>

#include <vtkContext2D.h>

#include <kinelab/render/clipping.hpp>

namespace kinelab_digitize {
namespace {

constexpr Rgb kStick{255, 220, 0};       // stick links without a colour of their own
constexpr Rgb kPoint{0, 255, 255};       // placed points
constexpr Rgb kCurrent{255, 0, 255};     // the current landmark's point
constexpr Rgb kPrediction{0, 255, 0};    // the predicted point
constexpr Rgb kTrajectory{255, 140, 0};  // a landmark's path over all frames
constexpr Rgb kOutline{0, 0, 0};         // the points' rim
constexpr double kGrabRadiusPx = 8.0;    // a press this near a point (widget px) drags it

// A model link's "#rrggbb" colour, or the stick colour.
Rgb link_colour(const std::string& hex) {
  const QColor c(QString::fromStdString(hex));
  if (hex.empty() || !c.isValid()) return kStick;
  return {static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()), static_cast<unsigned char>(c.blue())};
}

}  // namespace

FrameView::FrameView(QWidget* parent) : ImageSurface(parent) {
  setMouseTracking(true);
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::NoFocus);
}

FrameView::~FrameView() = default;

void FrameView::set_image(QImage image) {
  const bool new_size = image.size() != image_.size();
  image_ = std::move(image);
  if (new_size || !fitted_) fit();
  invalidate();
}

void FrameView::set_overlay(const kinelab::Points2D* points, const kinelab::BodyModel* model, Eigen::Index frame,
                            Eigen::Index landmark, std::optional<Eigen::Vector2d> prediction, OverlayMode mode) {
  points_ = points;
  model_ = model;
  frame_ = frame;
  landmark_ = landmark;
  prediction_ = prediction;
  mode_ = mode;
  invalidate();
}

Eigen::Vector2d FrameView::widget_to_image(const QPointF& w) const {
  return {(w.x() - offset_.x()) / scale_ - 0.5, (w.y() - offset_.y()) / scale_ - 0.5};
}

QPointF FrameView::image_to_widget(const Eigen::Vector2d& uv) const {
  return {offset_.x() + (uv.x() + 0.5) * scale_, offset_.y() + (uv.y() + 0.5) * scale_};
}

void FrameView::fit() {
  if (image_.isNull() || width() <= 0 || height() <= 0) return;
  scale_ = std::min(static_cast<double>(width()) / image_.width(), static_cast<double>(height()) / image_.height());
  offset_ = QPointF((width() - image_.width() * scale_) / 2.0, (height() - image_.height() * scale_) / 2.0);
  fitted_ = true;
  invalidate();
}

void FrameView::zoom_by(double factor) {
  const QPointF c(width() / 2.0, height() / 2.0);
  offset_ = c + (offset_ - c) * factor;
  scale_ *= factor;
  invalidate();
}

void FrameView::zoom_on(const Eigen::Vector2d& uv, double factor) {
  fit();
  scale_ *= factor;
  offset_ = QPointF(width() / 2.0 - (uv.x() + 0.5) * scale_, height() / 2.0 - (uv.y() + 0.5) * scale_);
  invalidate();
}

void FrameView::resizeEvent(QResizeEvent* event) {
  ImageSurface::resizeEvent(event);  // QOpenGLWidget's: the framebuffer follows the size
  fit();
}

const kinelab_draw::RgbImage& FrameView::paint_picture(int width_px, int height_px) {
  picture_.width_px = width_px;
  picture_.height_px = height_px;
  picture_.rgb.assign(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3, 0);
  if (image_.isNull()) return picture_;
  paint_camera();
  if (!points_) return picture_;
  lay_out_overlay();
  device_->set_target(&picture_, true);
  painter_->Begin(device_);
  struct EndPainting {  // End() even when painting throws: the painter holds the device
    vtkContext2D* p;
    ~EndPainting() { p->End(); }
  } end{painter_};
  item_->Paint(painter_);
  return picture_;
}

// Widget pixel (x, y) (its centre at x + 0.5) shows the image pixel under that centre.
void FrameView::paint_camera() {
  const QImage rgb = image_.format() == QImage::Format_RGB888 ? image_ : image_.convertToFormat(QImage::Format_RGB888);
  const int w = picture_.width_px, h = picture_.height_px;
  std::vector<int> column(static_cast<std::size_t>(w));
  for (int x = 0; x < w; ++x) {
    const int u = static_cast<int>(std::floor((x + 0.5 - offset_.x()) / scale_));
    column[static_cast<std::size_t>(x)] = u >= 0 && u < rgb.width() ? u : -1;
  }
  for (int y = 0; y < h; ++y) {
    const int v = static_cast<int>(std::floor((y + 0.5 - offset_.y()) / scale_));
    if (v < 0 || v >= rgb.height()) continue;
    const unsigned char* src = rgb.constScanLine(v);
    unsigned char* dst = picture_.rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * 3;
    for (int x = 0; x < w; ++x, dst += 3)
      if (const int u = column[static_cast<std::size_t>(x)]; u >= 0) std::copy_n(src + 3 * u, 3, dst);
  }
}

void FrameView::lay_out_overlay() {
  item_->height_px = picture_.height_px;
  auto& lines = item_->lines;
  auto& discs = item_->discs;
  lines.clear();
  discs.clear();
  item_->marks.clear();
  const kinelab::render::Rect pane{0.0, 0.0, static_cast<double>(width()), static_cast<double>(height())};
  auto widget = [&](Eigen::Index f, Eigen::Index l) -> std::optional<Eigen::Vector2d> {
    if (f < 0 || f >= points_->frames() || !points_->has(f, l)) return std::nullopt;
    const QPointF q = image_to_widget({points_->u(f, l), points_->v(f, l)});
    return Eigen::Vector2d(q.x(), q.y());
  };
  // A line between two widget points, clipped to the view by the 4-bit region codes.
  auto line = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Rgb& colour, double width_px,
                  std::vector<OverlayLine>* list = nullptr) {
    if (const auto s = kinelab::render::clip_segment({a, b}, pane))
      (list ? *list : lines).push_back({s->a, s->b, colour, width_px});
  };
  if (mode_ == OverlayMode::stick_figure && model_) {
    for (const auto& link : model_->links) {
      const auto from = points_->landmark_index(link.from), to = points_->landmark_index(link.to);
      if (!from || !to) continue;
      const auto a = widget(frame_, *from), b = widget(frame_, *to);
      if (a && b) line(*a, *b, link_colour(link.colour), 2.5);
    }
  }
  if (mode_ == OverlayMode::trajectory) {
    Eigen::Vector2d last = Eigen::Vector2d::Zero();
    bool has_last = false;
    for (Eigen::Index f = 0; f < points_->frames(); ++f) {
      const auto q = widget(f, landmark_);
      if (q && has_last) line(last, *q, kTrajectory, 2.0);
      has_last = q.has_value();  // a missing frame breaks the path
      if (q) {
        last = *q;
        discs.push_back({*q, 2.5, std::nullopt, kTrajectory, 1.0});
      }
    }
  }
  for (Eigen::Index l = 0; l < points_->landmark_count(); ++l) {
    if (mode_ == OverlayMode::trajectory && l != landmark_) continue;
    if (const auto q = widget(frame_, l)) {
      const bool current = l == landmark_;
      discs.push_back({*q, current ? 5.0 : 4.0, current ? kCurrent : kPoint, kOutline, 1.0});
    }
  }
  if (prediction_) {
    const QPointF c = image_to_widget(*prediction_);
    const Eigen::Vector2d centre(c.x(), c.y());
    line(centre - Eigen::Vector2d(8, 0), centre + Eigen::Vector2d(8, 0), kPrediction, 1.5, &item_->marks);
    line(centre - Eigen::Vector2d(0, 8), centre + Eigen::Vector2d(0, 8), kPrediction, 1.5, &item_->marks);
  }
}

std::optional<std::pair<Eigen::Index, Eigen::Index>> FrameView::point_near(const QPointF& w) const {
  if (!points_) return std::nullopt;
  std::optional<std::pair<Eigen::Index, Eigen::Index>> best;
  double best_d = kGrabRadiusPx;
  auto consider = [&](Eigen::Index f, Eigen::Index l) {
    if (f < 0 || f >= points_->frames() || !points_->has(f, l)) return;
    const QPointF q = image_to_widget({points_->u(f, l), points_->v(f, l)});
    const double d = std::hypot(q.x() - w.x(), q.y() - w.y());
    // The frame shown wins a tie with another frame's point at the same place.
    if (d < best_d || (d == best_d && f == frame_)) {
      best_d = d;
      best = std::make_pair(f, l);
    }
  };
  if (mode_ == OverlayMode::trajectory) {
    consider(frame_, landmark_);
    for (Eigen::Index f = 0; f < points_->frames(); ++f) consider(f, landmark_);
  } else {
    for (Eigen::Index l = 0; l < points_->landmark_count(); ++l) consider(frame_, l);
  }
  return best;
}

void FrameView::mousePressEvent(QMouseEvent* event) {
  press_at_ = event->localPos();
  if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
    pan_from_ = event->localPos();
  } else if (event->button() == Qt::LeftButton) {
    dragging_ = point_near(event->localPos());
    drag_at_.reset();
  }
}

void FrameView::mouseMoveEvent(QMouseEvent* event) {
  const Eigen::Vector2d uv = widget_to_image(event->localPos());
  emit cursor_moved(uv.x(), uv.y());
  if (pan_from_) {
    offset_ += event->localPos() - *pan_from_;
    pan_from_ = event->localPos();
    invalidate();
  } else if (dragging_ && (event->buttons() & Qt::LeftButton)) {
    drag_at_ = event->localPos();
  }
}

void FrameView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
    pan_from_.reset();
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  const QPointF at = event->localPos();
  const bool moved = std::hypot(at.x() - press_at_.x(), at.y() - press_at_.y()) > 2.0;
  if (dragging_ && moved) {
    const Eigen::Vector2d uv = widget_to_image(at);
    emit point_dragged(static_cast<qlonglong>(dragging_->first), static_cast<qlonglong>(dragging_->second), uv.x(),
                       uv.y());
  } else if (!moved) {
    const Eigen::Vector2d uv = widget_to_image(at);
    emit clicked(uv.x(), uv.y());
  }
  dragging_.reset();
}

void FrameView::wheelEvent(QWheelEvent* event) {
  const double factor = event->angleDelta().y() > 0 ? 1.25 : 0.8;
  const QPointF at = event->position();
  offset_ = at + (offset_ - at) * factor;
  scale_ *= factor;
  invalidate();
}

}  // namespace kinelab_digitize
