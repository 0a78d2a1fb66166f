#pragma once
/// \file
/// Zoom and the pane: which region of the projected picture a pane shows, the mapping from
/// projected coordinates (X2, Y2) to the pane's pixels, and lines projected, zoomed and
/// clipped to the pane (Yamada et al. 1987: Fig. 10 zooms the stick pictures; the paragraph
/// after eq. 3 clips what would fall outside the display).
///
/// ## Zoom: a centre and a width in world units
/// A Zoom is a lab point (metres) and a visible width (metres). The view projects the centre
/// (eq. 3) and the pane shows `width_m` across and `width_m · height_px / width_px` up and
/// down around it: pixels are square, the aspect is the pane's. To follow a landmark with a
/// fixed width, take the centre per frame from follow.hpp.
///
/// ## Pixels
/// Pixel coordinates are continuous: x from 0 (the pane's left edge) to width_px (its right
/// edge), y from 0 (the top edge) to height_px (the bottom edge), y down; pixel (i, j) covers
/// [i, i+1) × [j, j+1) and the window's centre maps to (width_px/2, height_px/2). Screen
/// metres map by
///   x_px = width_px/2  + (X2 − X2c) · px_per_m
///   y_px = height_px/2 − (Y2 − Y2c) · px_per_m,   px_per_m = width_px / width_m.
///
/// ## Clipping
/// Viewport::line projects both ends, maps them to pixels and clips the segment to the pane
/// [0, width_px] × [0, height_px] by region codes (clipping.hpp): nothing it returns lies
/// outside the pane. In these y-down coordinates the region bit `below` is the top edge.

#include <optional>

#include <Eigen/Core>

#include "kinelab/render/axonometric.hpp"
#include "kinelab/render/clipping.hpp"
#include "kinelab/render/render_export.hpp"

namespace kinelab::render {

/// A pane's size in pixels, both positive.
struct PaneSize {
  int width_px = 0;   ///< width, pixels
  int height_px = 0;  ///< height, pixels
};

/// The region a pane shows: a lab point at its centre and the width it spans, metres.
struct Zoom {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  ///< lab point at the pane's centre, metres
  double width_m = 0.0;                                ///< visible width, metres (> 0)
};

/// Projected coordinates (X2, Y2, metres) -> a pane's pixels (y down), for a window given by
/// its centre and width in screen metres. A plain value (no private layout): the constructor
/// checks the members; change them only through it.
struct KINELAB_RENDER_EXPORT PaneMapping {
  /// Throws std::invalid_argument when the centre is not finite, width_m is not positive
  /// and finite, or the pane is not at least 1 × 1 pixel.
  PaneMapping(const Eigen::Vector2d& centre_screen_m, double width_m, PaneSize pane);

  Eigen::Vector2d centre_screen_m;  ///< (X2, Y2) at the pane's centre, metres
  double width_m;                   ///< visible width, metres
  PaneSize pane;                    ///< the pane's size, pixels

  /// Pixel coordinates of a projected point (X2, Y2), metres.
  Eigen::Vector2d to_pixel(const Eigen::Vector2d& screen_m) const;
  /// Projected point (X2, Y2), metres, at pixel coordinates `pixel` (the inverse).
  Eigen::Vector2d to_screen(const Eigen::Vector2d& pixel) const;
  /// Pixels per metre, the same across and up and down: width_px / width_m.
  double px_per_m() const;
  /// Visible height, metres: width_m · height_px / width_px.
  double height_m() const;
  /// The visible region of the projected plane, metres (y up).
  Rect window_m() const;
  /// The pane, pixels: [0, width_px] × [0, height_px].
  Rect pane_px() const;
};

/// One view drawn in one pane: projection (eq. 3), zoom and clipping together. A plain value
/// of its two parts.
struct KINELAB_RENDER_EXPORT Viewport {
  /// The pane's centre is the projection of zoom.centre_m. Throws std::invalid_argument for
  /// a view with non-finite angles or a zoom or pane PaneMapping refuses.
  Viewport(const View& view, const Zoom& zoom, PaneSize pane);

  Axonometric projection;  ///< the view's projection
  PaneMapping mapping;     ///< projected coordinates -> the pane's pixels

  /// Pixel coordinates of a lab point (NaN for a NaN point: a missing landmark).
  Eigen::Vector2d to_pixel(const Eigen::Vector3d& xyz_m) const;
  /// The segment between two lab points, in pixels, clipped to the pane; nothing when no
  /// part of it is in the pane or an end is missing (NaN).
  std::optional<Segment2> line(const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m) const;
};

}  // namespace kinelab::render
