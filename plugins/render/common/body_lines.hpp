#pragma once
// The body model's stick links as lines in a pane: which side each link is on, its colour,
// and one frame's links projected, zoomed and clipped by a kinelab::render::Viewport.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <kinelab/data/body_model.hpp>
#include <kinelab/data/points3d.hpp>
#include <kinelab/render/viewport.hpp>

namespace kinelab_draw {

/// Which side of the body a link is on (from the model's landmark names left_*/right_).
enum class Side { invalid = 0, left, right, centre };

/// left when both ends are left_*, right when both are right_*, else centre.
Side side_of(const kinelab::StickLink& link);
/// left for a left_* landmark, right for right_*, else centre.
Side side_of_landmark(const std::string& landmark);

/// The colours, "#rrggbb": a side's (left blue, right red, centre grey), and trajectory k's.
const char* side_colour(Side side);
const char* trajectory_colour(std::size_t k);
/// A light tint of a side's colour (centre: dark grey), for lines that must not be taken for
/// a plotted series of the side's colour (render.plot's event lines).
const char* side_tint(Side side);
/// The colour of a highlighted link (the `highlight` parameter), "#00c0c0" (cyan: no side's,
/// path's or text's colour; the viewer's for picked links), and how much thicker than a side's
/// line it is drawn.
const char* highlight_colour();
constexpr double kHighlightWidthFactor = 2.5;

/// A model link as two columns of the points.
struct ColumnLink {
  Eigen::Index from = -1, to = -1;
  Side side = Side::invalid;
  bool highlighted = false;  ///< named by `highlight` (highlight_links.hpp)
};

/// The model's links whose two landmarks the points have. Throws kinelab::DataError when
/// there is none.
std::vector<ColumnLink> link_columns(const kinelab::Points3D& points, const kinelab::BodyModel& model);

/// One clipped line of a link in one frame.
struct FigureLine {
  kinelab::render::Segment2 px;  ///< pane pixels, inside the pane
  Side side = Side::invalid;     ///< its body side
  bool highlighted = false;      ///< drawn again over the others, thicker, in highlight_colour()
};

/// Appends frame `frame`'s links, clipped to the viewport's pane, to `out`.
void append_frame_lines(const kinelab::Points3D& points, const std::vector<ColumnLink>& links, Eigen::Index frame,
                        const kinelab::render::Viewport& viewport, std::vector<FigureLine>& out);

}  // namespace kinelab_draw
