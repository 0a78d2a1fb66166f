#include "kinelab/render/clipping.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinelab/number_text.hpp"

namespace kinelab::render {

bool Rect::valid() const {
  return std::isfinite(x_min) && std::isfinite(x_max) && std::isfinite(y_min) && std::isfinite(y_max) &&
         x_min <= x_max && y_min <= y_max;
}

std::uint8_t region_code(const Eigen::Vector2d& p, const Rect& rect) {
  std::uint8_t code = region::inside;
  if (p.x() < rect.x_min) code |= region::left;
  else if (p.x() > rect.x_max) code |= region::right;
  if (p.y() < rect.y_min) code |= region::below;
  else if (p.y() > rect.y_max) code |= region::above;
  return code;
}

namespace {

// Where the line through `from` and `to` meets the edge of the first bit set in `code`,
// computed from the original end points; the edge's coordinate is set exactly. The
// division is safe: a bit is set for one end only when the ends differ in that coordinate
// (the other end is on the edge's side or beyond the opposite one, else the codes would
// share the bit and the segment would have been rejected).
Eigen::Vector2d meet_edge(const Eigen::Vector2d& from, const Eigen::Vector2d& to, std::uint8_t code,
                          const Rect& rect) {
  const Eigen::Vector2d d = to - from;
  if (code & (region::left | region::right)) {
    const double x = (code & region::left) ? rect.x_min : rect.x_max;
    return {x, from.y() + d.y() * (x - from.x()) / d.x()};
  }
  const double y = (code & region::below) ? rect.y_min : rect.y_max;
  return {from.x() + d.x() * (y - from.y()) / d.y(), y};
}

}  // namespace

std::optional<Segment2> clip_segment(const Segment2& segment, const Rect& rect) {
  if (!rect.valid())
    throw std::invalid_argument("clip_segment: the rectangle x " + number_text(rect.x_min) + ".." +
                                number_text(rect.x_max) + ", y " + number_text(rect.y_min) + ".." +
                                number_text(rect.y_max) + " must be finite with min <= max");
  if (!segment.a.allFinite() || !segment.b.allFinite()) return std::nullopt;

  Segment2 out = segment;
  std::uint8_t code_a = region_code(out.a, rect);
  std::uint8_t code_b = region_code(out.b, rect);
  // Each pass moves one end point onto one edge line; an end point needs at most one move
  // per axis, so four passes always settle. The bound guards against rounding only.
  constexpr int max_moves = 8;
  for (int moves = 0;; ++moves) {
    if ((code_a | code_b) == region::inside) return out;
    if ((code_a & code_b) != region::inside) return std::nullopt;
    if (moves == max_moves) break;
    // Move the end point that is outside; from the original segment, so both ends are
    // computed on the same line and rounding does not accumulate.
    if (code_a != region::inside) {
      out.a = meet_edge(segment.a, segment.b, code_a, rect);
      code_a = region_code(out.a, rect);
    } else {
      out.b = meet_edge(segment.b, segment.a, code_b, rect);
      code_b = region_code(out.b, rect);
    }
  }
  // Not settled: only when the line passes a corner within rounding, so that moving one
  // coordinate onto its edge pushes the other a last bit across its edge and back. The end
  // points are then within rounding of that corner: keep them, clamped into the rectangle.
  const auto clamp = [&rect](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(std::clamp(p.x(), rect.x_min, rect.x_max), std::clamp(p.y(), rect.y_min, rect.y_max));
  };
  return Segment2{clamp(out.a), clamp(out.b)};
}

}  // namespace kinelab::render
