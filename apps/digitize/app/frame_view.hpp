#pragma once
// The picture of one frame with what has been digitized drawn over it, on VTK's Qt widget
// (kinelab_surface::ImageSurface, as the viewer's panes): the camera picture at the view's
// zoom and pan (nearest pixel), then the overlay painted by the pipeline's CPU Context2D
// device (overlay_item.hpp): the stick figure of the points of this frame (the body model's
// links, clipped to the view with the SDK render library's region-code clipping), the
// points, the current landmark's prediction, and in trajectory mode one landmark's path over
// all frames. Zoom (wheel, keys) and pan (right or middle drag) change only the view. A left
// click reports the image point; a left drag that starts on a point moves that point: any
// landmark's point of this frame with the stick figure, any frame's point of the current
// landmark with its trajectory.

#include <optional>
#include <utility>
#include <vector>

#include <QImage>

#include <vtkNew.h>

#include <Eigen/Core>

#include <kinelab/data/body_model.hpp>
#include <kinelab/data/points2d.hpp>

#include "image_surface.hpp"
#include "overlay_item.hpp"
#include "raster_device_2d.hpp"

class vtkContext2D;

namespace kinelab_digitize {

/// What the overlay shows.
enum class OverlayMode { invalid = 0, stick_figure, trajectory };

class FrameView : public kinelab_surface::ImageSurface {
  Q_OBJECT
 public:
  explicit FrameView(QWidget* parent = nullptr);
  ~FrameView() override;

  /// The frame's picture (already adjusted for brightness and contrast).
  void set_image(QImage image);
  /// What to draw over it: all points, the frame shown, the current landmark, its prediction.
  void set_overlay(const kinelab::Points2D* points, const kinelab::BodyModel* model, Eigen::Index frame,
                   Eigen::Index landmark, std::optional<Eigen::Vector2d> prediction, OverlayMode mode);

  /// Image point (px, origin top-left, pixel centres at whole numbers) under widget point `w`.
  Eigen::Vector2d widget_to_image(const QPointF& w) const;
  /// Widget point of image point `uv`.
  QPointF image_to_widget(const Eigen::Vector2d& uv) const;

  void zoom_by(double factor);   ///< about the view's centre
  void fit();                    ///< the whole image in view
  void zoom_on(const Eigen::Vector2d& uv, double factor);  ///< `factor` × the fitted scale, uv at the centre

 signals:
  void clicked(double u, double v);                                    ///< left click, image px
  void point_dragged(qlonglong frame, qlonglong landmark, double u, double v);  ///< a drag ended, image px
  void cursor_moved(double u, double v);                               ///< image px under the mouse

 protected:
  const kinelab_draw::RgbImage& paint_picture(int width_px, int height_px) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// The camera picture at the zoom and pan into picture_ (black around it).
  void paint_camera();
  /// The overlay's lines and discs in widget pixels into item_.
  void lay_out_overlay();
  /// The (frame, landmark) of the point drawn nearest `w` within the grab radius.
  std::optional<std::pair<Eigen::Index, Eigen::Index>> point_near(const QPointF& w) const;

  QImage image_;
  const kinelab::Points2D* points_ = nullptr;
  const kinelab::BodyModel* model_ = nullptr;
  Eigen::Index frame_ = 0, landmark_ = 0;
  std::optional<Eigen::Vector2d> prediction_;
  OverlayMode mode_ = OverlayMode::stick_figure;
  double scale_ = 1.0;                 // widget px per image px
  QPointF offset_;                     // widget point of image point (-0.5, -0.5), the image's corner
  bool fitted_ = false;
  std::optional<QPointF> pan_from_;
  std::optional<std::pair<Eigen::Index, Eigen::Index>> dragging_;
  std::optional<QPointF> drag_at_;
  QPointF press_at_;
  kinelab_draw::RgbImage picture_;  // what the surface shows
  vtkNew<OverlayItem> item_;
  vtkNew<kinelab_draw::RasterDevice2D> device_;
  vtkNew<vtkContext2D> painter_;
};

}  // namespace kinelab_digitize
