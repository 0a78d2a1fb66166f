#include "kinelab/render/viewport.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kinelab/number_text.hpp"

namespace kinelab::render {

PaneMapping::PaneMapping(const Eigen::Vector2d& centre_screen_m, double width_m, PaneSize pane)
    : centre_screen_m_(centre_screen_m), width_m_(width_m), pane_(pane), px_per_m_(0.0) {
  if (!centre_screen_m.allFinite())
    throw std::invalid_argument("PaneMapping: the centre (" + number_text(centre_screen_m.x()) + ", " +
                                number_text(centre_screen_m.y()) + ") must be finite");
  if (!(std::isfinite(width_m) && width_m > 0.0))
    throw std::invalid_argument("PaneMapping: width_m = " + number_text(width_m) + " must be positive and finite");
  if (pane.width_px < 1 || pane.height_px < 1)
    throw std::invalid_argument("PaneMapping: the pane " + std::to_string(pane.width_px) + " x " +
                                std::to_string(pane.height_px) + " px must be at least 1 x 1 px");
  px_per_m_ = pane.width_px / width_m;
}

Eigen::Vector2d PaneMapping::to_pixel(const Eigen::Vector2d& screen_m) const {
  return {0.5 * pane_.width_px + (screen_m.x() - centre_screen_m_.x()) * px_per_m_,
          0.5 * pane_.height_px - (screen_m.y() - centre_screen_m_.y()) * px_per_m_};
}

Eigen::Vector2d PaneMapping::to_screen(const Eigen::Vector2d& pixel) const {
  return {centre_screen_m_.x() + (pixel.x() - 0.5 * pane_.width_px) / px_per_m_,
          centre_screen_m_.y() - (pixel.y() - 0.5 * pane_.height_px) / px_per_m_};
}

double PaneMapping::height_m() const { return width_m_ * pane_.height_px / pane_.width_px; }

Rect PaneMapping::window_m() const {
  const double half_w = 0.5 * width_m_;
  const double half_h = 0.5 * height_m();
  return {centre_screen_m_.x() - half_w, centre_screen_m_.y() - half_h, centre_screen_m_.x() + half_w,
          centre_screen_m_.y() + half_h};
}

Rect PaneMapping::pane_px() const {
  return {0.0, 0.0, static_cast<double>(pane_.width_px), static_cast<double>(pane_.height_px)};
}

Viewport::Viewport(const View& view, const Zoom& zoom, PaneSize pane)
    : projection_(view), mapping_(projection_.screen(zoom.centre_m), zoom.width_m, pane) {}

Eigen::Vector2d Viewport::to_pixel(const Eigen::Vector3d& xyz_m) const {
  return mapping_.to_pixel(projection_.screen(xyz_m));
}

std::optional<Segment2> Viewport::line(const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m) const {
  return clip_segment(Segment2{to_pixel(a_m), to_pixel(b_m)}, mapping_.pane_px());
}

}  // namespace kinelab::render
