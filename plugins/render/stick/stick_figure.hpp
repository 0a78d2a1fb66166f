#pragma once
// The geometry of one stroboscopic stick picture, in the pane's pixels (y down): every link
// of every drawn frame and the trajectories, projected (eq. 3), zoomed and clipped to the
// pane by kinelab::render, and the axis ticks. No drawing toolkit here.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <kinelab/data/body_model.hpp>
#include <kinelab/data/points3d.hpp>
#include <kinelab/render/viewport.hpp>

#include "stick_sampling.hpp"
#include "stick_settings.hpp"

namespace kinelab_stick {

/// Which side of the body a link is on (from the model's landmark names left_*/right_).
enum class Side { invalid = 0, left, right, centre };

/// left when both ends are left_*, right when both are right_*, else centre.
Side side_of(const kinelab::StickLink& link);

/// One clipped line of a link in one frame.
struct FigureLine {
  kinelab::render::Segment2 px;  ///< pane pixels, inside the pane
  Side side = Side::invalid;     ///< its body side
};

/// An axis tick: where (pixels along the axis: x from the left, y from the top) and its label.
struct Tick {
  double px = 0.0;
  std::string label;
};

/// The picture's geometry.
struct StickFigure {
  kinelab::render::PaneSize pane;           ///< the pane, pixels
  std::vector<FigureLine> links;            ///< every clipped link of every drawn frame
  std::vector<std::vector<kinelab::render::Segment2>> trajectories;  ///< per settings.trajectory
  std::vector<Tick> x_ticks, y_ticks;       ///< screen axes, metres
  std::string x_label, y_label;             ///< axis titles with units
  std::size_t frames_drawn = 0;             ///< sampled frames drawn
};

/// Builds the figure for `pane`. `on_frame(k)` is called after frame k of the sampling (it may
/// throw to stop). Throws kinelab::DataError when the followed landmark is never present.
StickFigure build_stick_figure(const kinelab::Points3D& points, const kinelab::BodyModel& model,
                               const Sampling& sampling, const StickSettings& settings,
                               kinelab::render::PaneSize pane, const std::function<void(std::size_t)>& on_frame);

}  // namespace kinelab_stick
