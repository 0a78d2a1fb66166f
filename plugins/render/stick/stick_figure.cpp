#include "stick_figure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include <kinelab/error.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/render/follow.hpp>

#include "zoom_fit.hpp"

namespace kinelab_stick {

namespace kr = kinelab::render;

namespace {

Eigen::Index column(const kinelab::Points3D& points, const std::string& landmark, const char* param) {
  const auto c = points.landmark_index(landmark);
  if (!c) throw kinelab::DataError(std::string(param) + ": landmark '" + landmark + "' is not in the points");
  return *c;
}

// The zoom: a fixed centre, the followed landmark's mean over the drawn frames, or the
// fit of every drawn landmark's projection (zoom_fit.hpp).
kr::Zoom choose_zoom(const kinelab::Points3D& points, const Sampling& sampling, const StickSettings& settings,
                     const kr::Axonometric& projection, kr::PaneSize pane) {
  if (settings.zoom_centre_m) return {*settings.zoom_centre_m, *settings.zoom_width_m};
  if (!settings.follow.empty()) {
    try {
      const kr::LandmarkFollow follow(points, settings.follow, *settings.zoom_width_m);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const auto f : sampling.frames) sum += follow.centres_m[static_cast<std::size_t>(f)];
      return {sum / static_cast<double>(sampling.frames.size()), follow.width_m};
    } catch (const std::invalid_argument& e) {
      throw kinelab::DataError(std::string("follow: ") + e.what());
    }
  }
  return kinelab_draw::fit_zoom(points, sampling.frames, projection, pane, settings.zoom_width_m);
}

void axis_labels(const StickSettings& settings, StickFigure& fig) {
  std::tie(fig.x_label, fig.y_label) = kinelab_draw::axis_titles(settings.plane);
}

}  // namespace

StickFigure build_stick_figure(const kinelab::Points3D& points, const kinelab::BodyModel& model,
                               const Sampling& sampling, const kinelab_draw::EventInputs& events,
                               const StickSettings& settings, kr::PaneSize pane,
                               const std::function<void(std::size_t)>& on_frame) {
  const kr::Axonometric projection(settings.view);
  const kr::Viewport viewport(settings.view, choose_zoom(points, sampling, settings, projection, pane), pane);
  StickFigure fig;
  fig.pane = pane;
  auto links = kinelab_draw::link_columns(points, model);
  kinelab_draw::mark_highlighted(points, settings.highlight, links);
  fig.highlighted = kinelab_draw::highlight_names(settings.highlight);
  for (std::size_t k = 0; k < sampling.frames.size(); ++k) {
    const auto f = sampling.frames[k];
    kinelab_draw::append_frame_lines(points, links, f, viewport, fig.links);
    ++fig.frames_drawn;
    on_frame(k);
  }
  // Trajectories through every row of the window (or of the trial), not only the drawn ones.
  const auto first = settings.trajectory_over_trial ? Eigen::Index{0} : sampling.frames.front();
  const auto last = settings.trajectory_over_trial ? points.frames() - 1 : sampling.frames.back();
  for (const auto& name : settings.trajectory) {
    const auto c = column(points, name, "trajectory");
    auto& path = fig.trajectories.emplace_back();
    for (Eigen::Index f = first; f < last; ++f)
      if (const auto s = viewport.line(points.at(f, c), points.at(f + 1, c))) path.push_back(*s);
  }
  fig.marked_events =
      kinelab_draw::append_event_marks(points, events, sampling.from_s, sampling.to_s, viewport, fig.marks);
  kinelab_draw::viewport_ticks(viewport, 8, 6, fig.x_ticks, fig.y_ticks);
  axis_labels(settings, fig);
  return fig;
}

}  // namespace kinelab_stick
