#pragma once
// The geometry of one stick picture in its pane's pixels (y down): clipped links, clipped
// trajectories, event markers, axis ticks and titles. render.stick fills it with many frames superimposed,
// render.animation with one frame at a time. No drawing toolkit here.
#include <cstddef>
#include <string>
#include <vector>

#include <kinelab/render/viewport.hpp>

#include "axis_ticks.hpp"
#include "body_lines.hpp"
#include "event_marks.hpp"

namespace kinelab_draw {

/// A stick picture's geometry.
struct StickPicture {
  kinelab::render::PaneSize pane;           ///< the pane, pixels
  std::vector<FigureLine> links;            ///< every clipped link drawn
  std::vector<std::vector<kinelab::render::Segment2>> trajectories;  ///< one path per traced landmark
  std::vector<Tick> x_ticks, y_ticks;       ///< screen axes, metres
  std::string x_label, y_label;             ///< axis titles with units
  std::size_t frames_drawn = 0;             ///< frames whose links are drawn
  std::vector<EventMark> marks;             ///< event markers, inside the pane
  std::vector<MarkedEvent> marked_events;   ///< the events of `marks`, for descriptions
  std::vector<std::string> highlighted;     ///< legend entries of the highlighted links (highlight_names)
};

}  // namespace kinelab_draw
