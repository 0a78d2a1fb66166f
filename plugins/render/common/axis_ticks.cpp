#include "axis_ticks.hpp"

#include <algorithm>
#include <cmath>

#include <kinelab/number_text.hpp>

namespace kinelab_draw {

std::vector<std::pair<double, std::string>> nice_ticks(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) { step = m * mag; break; }
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  std::vector<std::pair<double, std::string>> out;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) {
    const double shown = std::abs(v) < 1e-9 * step ? 0.0 : v;
    out.emplace_back(v, kinelab::fixed_text(shown, decimals));
  }
  return out;
}

void viewport_ticks(const kinelab::render::Viewport& viewport, int x_target, int y_target, std::vector<Tick>& x_ticks,
                    std::vector<Tick>& y_ticks) {
  const kinelab::render::Rect window = viewport.mapping.window_m();
  for (const auto& [v, label] : nice_ticks(window.x_min, window.x_max, x_target))
    x_ticks.push_back({viewport.mapping.to_pixel({v, 0.0}).x(), label});
  for (const auto& [v, label] : nice_ticks(window.y_min, window.y_max, y_target))
    y_ticks.push_back({viewport.mapping.to_pixel({0.0, v}).y(), label});
}

std::pair<std::string, std::string> axis_titles(std::optional<kinelab::render::Plane> plane) {
  using kinelab::render::Plane;
  if (plane == Plane::sagittal) return {"X, forward (m)", "Y, up (m)"};
  if (plane == Plane::frontal) return {"−Z, to the left (m)", "Y, up (m)"};
  if (plane == Plane::transverse) return {"X, forward (m)", "−Z, to the left (m)"};
  return {"X2, across the view (m)", "Y2, up the view (m)"};
}

}  // namespace kinelab_draw
