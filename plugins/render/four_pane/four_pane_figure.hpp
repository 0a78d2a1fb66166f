#pragma once
// The geometry of render.four_pane's picture: one frame's links in the three fixed planes and
// one free view, each projected (eq. 3), zoomed to one shared scale and clipped to its own
// pane by kinelab::render, with each pane's ticks and titles. No drawing toolkit here.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <kinelab/data/body_model.hpp>
#include <kinelab/data/points3d.hpp>

#include "axis_ticks.hpp"
#include "body_lines.hpp"
#include "event_marks.hpp"
#include "four_pane_layout.hpp"
#include "four_pane_settings.hpp"

namespace kinelab_four_pane {

/// One pane's geometry, in the pane's pixels (y down).
struct PaneFigure {
  std::string title;                           ///< the view, e.g. "Sagittal plane (X–Y), seen from the right"
  kinelab::render::PaneSize pane;              ///< its size
  std::vector<kinelab_draw::FigureLine> lines;  ///< the frame's links, clipped to the pane
  std::vector<std::vector<kinelab::render::Segment2>> trajectories;  ///< one path per traced landmark, clipped
  std::vector<kinelab_draw::EventMark> marks;   ///< where the trial's events happened, inside the pane
  std::vector<kinelab_draw::Tick> x_ticks, y_ticks;  ///< metres
  std::string x_label, y_label;                ///< axis titles with units
};

/// The picture's geometry: panes in FourPaneLayout's order.
struct FourPaneFigure {
  std::array<PaneFigure, 4> panes;
  double width_m = 0.0;  ///< every pane's visible width, m
  std::string trajectory_legend;  ///< the legend entry of the paths ("" for none)
  std::string highlight_legend;   ///< the legend entry of the highlighted links ("" for none)
  std::vector<kinelab_draw::MarkedEvent> marked_events;  ///< events marked in at least one pane, in time order
};

/// The views of the four panes: sagittal, frontal, transverse, the free view.
std::array<kinelab::render::View, 4> pane_views(const FourPaneSettings& settings);

/// Builds the figure of row `frame`, with a marker where each of `events` happened (the
/// foot's place at its own instant, e.g. the footprints of the contacts) in every pane that
/// shows that place. Throws kinelab::DataError when no landmark of the model's links is
/// present in that frame.
FourPaneFigure build_four_pane_figure(const kinelab::Points3D& points, const kinelab::BodyModel& model,
                                      Eigen::Index frame, const kinelab_draw::EventInputs& events,
                                      const FourPaneSettings& settings,
                                      const FourPaneLayout& layout);

}  // namespace kinelab_four_pane
