#pragma once
/// \file
/// Line clipping by 4-bit region codes (Cohen–Sutherland; the paper's "4-bit code region
/// method", its ref. 15): the part of a 2D segment inside an axis-aligned rectangle, so a
/// zoomed picture never draws outside its pane (Yamada et al. 1987, the paragraph after
/// eq. 3 and Fig. 4).
///
/// ## Region codes
/// Each end point gets 4 bits, one per edge it lies beyond: left (x < x_min), right
/// (x > x_max), below (y < y_min), above (y > y_max). Code 0 is inside; the rectangle is
/// closed, so a point on an edge or a corner is inside. The codes are a bit mask, not an
/// enumeration: 0 means "no edge crossed", which is why it is not an "invalid" value.
/// "below"/"above" refer to the y axis of the rectangle's own coordinates: in pixel
/// coordinates (y down) "below" (y < y_min) is the pane's top edge.
///
/// ## The algorithm
/// Both codes 0: the segment is inside (accept). Codes sharing a bit: both ends beyond the
/// same edge, nothing is inside (reject). Otherwise an end point outside is moved to where
/// the segment's line meets one edge it lies beyond (left, right, below, above, in that
/// order), its code recomputed, and the test repeated. The meeting point is always computed
/// from the original end points, with the edge coordinate set exactly, so rounding does not
/// accumulate; each end point moves at most twice, once per axis. (Should rounding at a
/// corner the line passes within an ulp of keep an end point hopping between two edges, the
/// passes are bounded and the end points, then within rounding of that corner, are clamped
/// into the rectangle: whatever comes back lies inside it.)
/// The result keeps the segment's direction (its `a` is the part nearer the input's `a`).
/// A segment that only touches the rectangle (at a corner or along no length of an edge)
/// comes back as the touching point, a segment of length 0; a point (a == b) comes back
/// as itself when inside. End points that are not finite (NaN: a missing landmark) give
/// nothing.

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "kinelab/render/render_export.hpp"

namespace kinelab::render {

/// A closed axis-aligned rectangle, x_min <= x_max and y_min <= y_max (a zero width or
/// height is allowed: the rectangle is then a segment or a point).
struct KINELAB_RENDER_EXPORT Rect {
  double x_min = 0.0;  ///< left edge
  double y_min = 0.0;  ///< edge of smallest y
  double x_max = 0.0;  ///< right edge
  double y_max = 0.0;  ///< edge of largest y

  /// True when both ranges are ordered and all four numbers are finite.
  bool valid() const;
};

/// A 2D line segment from `a` to `b`.
struct Segment2 {
  Eigen::Vector2d a;  ///< start
  Eigen::Vector2d b;  ///< end
};

/// The bits of a region code.
namespace region {
inline constexpr std::uint8_t inside = 0;  ///< no bit: within the closed rectangle
inline constexpr std::uint8_t left = 1;    ///< x < x_min
inline constexpr std::uint8_t right = 2;   ///< x > x_max
inline constexpr std::uint8_t below = 4;   ///< y < y_min
inline constexpr std::uint8_t above = 8;   ///< y > y_max
}  // namespace region

/// The 4-bit region code of `p` against `rect` (bits of namespace region). A NaN
/// coordinate sets no bit for its axis (comparisons with NaN are false); clip_segment
/// refuses such points before coding them.
KINELAB_RENDER_EXPORT std::uint8_t region_code(const Eigen::Vector2d& p, const Rect& rect);

/// The part of `segment` inside `rect`, or nothing when no point of it is inside (or an end
/// point is not finite). Throws std::invalid_argument when `rect` is not valid().
KINELAB_RENDER_EXPORT std::optional<Segment2> clip_segment(const Segment2& segment, const Rect& rect);

}  // namespace kinelab::render
