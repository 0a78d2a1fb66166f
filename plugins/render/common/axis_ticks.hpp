#pragma once
// A pane's axes: round tick values in metres at their pixels, and the axis titles of a view.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <kinelab/render/axonometric.hpp>
#include <kinelab/render/viewport.hpp>

namespace kinelab_draw {

/// An axis tick: where (pixels along the axis: x from the left, y from the top) and its label.
struct Tick {
  double px = 0.0;
  std::string label;
};

/// Round steps of 1, 2 or 5 times a power of ten, about `target` ticks over [lo, hi]:
/// (value, label) pairs.
std::vector<std::pair<double, std::string>> nice_ticks(double lo, double hi, int target);

/// The ticks of a viewport's screen axes, metres: about `x_target` across, `y_target` up.
void viewport_ticks(const kinelab::render::Viewport& viewport, int x_target, int y_target, std::vector<Tick>& x_ticks,
                    std::vector<Tick>& y_ticks);

/// Axis titles with units for a fixed plane, or the free view's X2/Y2 (plane: nullopt).
std::pair<std::string, std::string> axis_titles(std::optional<kinelab::render::Plane> plane);

}  // namespace kinelab_draw
