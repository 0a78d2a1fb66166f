#include "stroke_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kinelab_draw {

void add_segment(CoverageRaster& raster, double ax, double ay, double bx, double by, double width_px) {
  const double dx = bx - ax, dy = by - ay, length = std::hypot(dx, dy);
  if (length <= 0 || width_px <= 0) return;
  // Half the width along the left normal; the corners in one turning order for every direction.
  const double nx = -dy / length * 0.5 * width_px, ny = dx / length * 0.5 * width_px;
  const double corners[8] = {ax - nx, ay - ny, bx - nx, by - ny, bx + nx, by + ny, ax + nx, ay + ny};
  raster.add_polygon(corners, 4);
}

void arc_points(double cx, double cy, double rx, double ry, double start_deg, double stop_deg, std::vector<double>& xy) {
  const double r = std::max({rx, ry, 0.02});
  // A chord of angle a lies r (1 - cos(a/2)) inside the circle: at most 0.01 px here.
  const double max_step = 2 * std::acos(std::max(-1.0, 1 - 0.01 / r));
  const double sweep = (stop_deg - start_deg) * std::numbers::pi / 180;
  const int steps = std::max(8, static_cast<int>(std::ceil(std::fabs(sweep) / max_step)));
  const double a0 = start_deg * std::numbers::pi / 180;
  for (int k = 0; k <= steps; ++k) {
    const double a = a0 + sweep * k / steps;
    xy.push_back(cx + rx * std::cos(a));
    xy.push_back(cy + ry * std::sin(a));
  }
}

}  // namespace kinelab_draw
