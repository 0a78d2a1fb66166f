#include "kinelab/render/viewport.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kinelab/number_text.hpp"

namespace kinelab::render {

PaneMapping::PaneMapping(const Eigen::Vector2d& centre, double width, PaneSize size)
    : centre_screen_m(centre), width_m(width), pane(size) {
  if (!centre.allFinite())
    throw std::invalid_argument("PaneMapping: the centre (" + number_text(centre.x()) + ", " +
                                number_text(centre.y()) + ") must be finite");
  if (!(std::isfinite(width) && width > 0.0))
    throw std::invalid_argument("PaneMapping: width_m = " + number_text(width) + " must be positive and finite");
  if (size.width_px < 1 || size.height_px < 1)
    throw std::invalid_argument("PaneMapping: the pane " + std::to_string(size.width_px) + " x " +
                                std::to_string(size.height_px) + " px must be at least 1 x 1 px");
}

double PaneMapping::px_per_m() const { return pane.width_px / width_m; }

Eigen::Vector2d PaneMapping::to_pixel(const Eigen::Vector2d& screen_m) const {
  const double s = px_per_m();
  return {0.5 * pane.width_px + (screen_m.x() - centre_screen_m.x()) * s,
          0.5 * pane.height_px - (screen_m.y() - centre_screen_m.y()) * s};
}

Eigen::Vector2d PaneMapping::to_screen(const Eigen::Vector2d& pixel) const {
  const double s = px_per_m();
  return {centre_screen_m.x() + (pixel.x() - 0.5 * pane.width_px) / s,
          centre_screen_m.y() - (pixel.y() - 0.5 * pane.height_px) / s};
}

double PaneMapping::height_m() const { return width_m * pane.height_px / pane.width_px; }

Rect PaneMapping::window_m() const {
  const double half_w = 0.5 * width_m;
  const double half_h = 0.5 * height_m();
  return {centre_screen_m.x() - half_w, centre_screen_m.y() - half_h, centre_screen_m.x() + half_w,
          centre_screen_m.y() + half_h};
}

Rect PaneMapping::pane_px() const {
  return {0.0, 0.0, static_cast<double>(pane.width_px), static_cast<double>(pane.height_px)};
}

Viewport::Viewport(const View& view, const Zoom& zoom, PaneSize pane)
    : projection(view), mapping(projection.screen(zoom.centre_m), zoom.width_m, pane) {}

Eigen::Vector2d Viewport::to_pixel(const Eigen::Vector3d& xyz_m) const {
  return mapping.to_pixel(projection.screen(xyz_m));
}

std::optional<Segment2> Viewport::line(const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m) const {
  return clip_segment(Segment2{to_pixel(a_m), to_pixel(b_m)}, mapping.pane_px());
}

}  // namespace kinelab::render
