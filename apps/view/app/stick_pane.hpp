#pragma once
// One pane of the viewer, on VTK's Qt widget (kinelab_surface::ImageSurface): the stick
// figure of the shown frame laid out by the render library's Viewport (eq. 3, the zoom, the
// pixel mapping and Cohen–Sutherland clipping the pipeline's pictures use, pane_content.hpp)
// and painted by render.stick's Context2D item on the pipeline's CPU device (pane_item.hpp).
// A fixed plane (sagittal, frontal, transverse) or the free view, which a left drag turns
// (φ across, θ up and down). A right drag (or a shift + left drag) draws a rubber band and
// zooms to it; a click picks the link under the mouse; a double click fits the whole trial
// again.
#include <memory>
#include <optional>

#include <QPoint>

#include <kinelab/render/viewport.hpp>

#include <vtkSmartPointer.h>

#include "image_surface.hpp"
#include "orbit.hpp"
#include "scene.hpp"

class QRubberBand;

namespace kinelab_draw {
class RasterPainter;
}

namespace kinelab_view {

class PaneItem;

class StickPane : public kinelab_surface::ImageSurface {
  Q_OBJECT
 public:
  /// `plane` Plane::invalid: the free view.
  StickPane(const Scene* scene, kinelab::render::Plane plane, QWidget* parent = nullptr);
  ~StickPane() override;

  void set_frame(Eigen::Index frame);
  void set_trajectories(bool on);
  void set_selection(std::vector<std::size_t> links);
  void set_orbit(const Orbit& orbit);
  void reset_zoom();
  void scene_changed();

  bool free() const { return plane_ == kinelab::render::Plane::invalid; }
  const Orbit& orbit() const { return orbit_; }
  kinelab::render::View view() const;
  /// True when no landmark is present in any frame (nothing is open yet).
  bool empty() const;
  /// The zoom shown: the rubber band's, or the whole trial fitted.
  kinelab::render::Zoom zoom() const;
  /// The Viewport the pane draws with at its current size.
  kinelab::render::Viewport viewport() const;
  /// "sagittal" or "free: φ = 12.0°, θ = -5.0°".
  QString label() const;

 signals:
  void orbitChanged();
  void linkClicked(std::size_t link);
  void zoomChanged();

 protected:
  const kinelab_draw::RgbImage& paint_picture(int width_px, int height_px) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

 private:
  const Scene* scene_;
  kinelab::render::Plane plane_;
  Orbit orbit_;
  std::optional<kinelab::render::Zoom> zoom_;
  Eigen::Index frame_ = 0;
  bool trajectories_ = false;
  std::vector<std::size_t> selection_;
  QPoint press_, last_;
  bool dragging_ = false, banding_ = false;
  QRubberBand* band_ = nullptr;
  vtkSmartPointer<PaneItem> item_;
  std::unique_ptr<kinelab_draw::RasterPainter> painter_;  // the pipeline's CPU device, at the pane's size
};

}  // namespace kinelab_view
