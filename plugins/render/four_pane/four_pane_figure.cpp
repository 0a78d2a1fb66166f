#include "four_pane_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <kinelab/error.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/render/viewport.hpp>

namespace kinelab_four_pane {

namespace kr = kinelab::render;

namespace {

struct Extent {
  Eigen::Vector2d lo, hi;  ///< projected bounding box, screen metres
};

// The projected bounding box of the frame's landmarks that the links use.
Extent extent(const kinelab::Points3D& points, const std::vector<kinelab_draw::ColumnLink>& links, Eigen::Index frame,
              const kr::Axonometric& projection) {
  Extent e{Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
           Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity())};
  for (const auto& link : links)
    for (const auto c : {link.from, link.to})
      if (points.has(frame, c)) {
        const Eigen::Vector2d p = projection.screen(points.at(frame, c));
        e.lo = e.lo.cwiseMin(p);
        e.hi = e.hi.cwiseMax(p);
      }
  return e;
}

std::string pane_title(std::size_t k, const FourPaneSettings& s) {
  switch (k) {
    case 0: return "Sagittal plane (X–Y), seen from the right";
    case 1: return "Frontal plane (Y–Z), seen from the front";
    case 2: return "Transverse plane (X–Z), seen from above";
    default:
      return "Free view, φ = " + kinelab::number_text(s.phi_deg) + "°, θ = " + kinelab::number_text(s.theta_deg) + "°";
  }
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::array<kr::View, 4> pane_views(const FourPaneSettings& settings) {
  return {kr::plane_view(kr::Plane::sagittal), kr::plane_view(kr::Plane::frontal),
          kr::plane_view(kr::Plane::transverse), kr::View::from_degrees(settings.phi_deg, settings.theta_deg)};
}

FourPaneFigure build_four_pane_figure(const kinelab::Points3D& points, const kinelab::BodyModel& model,
                                      Eigen::Index frame, const kinelab_draw::EventInputs& events,
                                      const FourPaneSettings& settings,
                                      const FourPaneLayout& layout) {
  auto links = kinelab_draw::link_columns(points, model);
  kinelab_draw::mark_highlighted(points, settings.highlight, links);
  const auto views = pane_views(settings);
  std::array<Extent, 4> extents;
  double fit_m = 0.5;  // at least half a metre across
  for (std::size_t k = 0; k < 4; ++k) {
    extents[k] = extent(points, links, frame, kr::Axonometric(views[k]));
    if (!extents[k].lo.allFinite())
      throw kinelab::DataError("no landmark of the model's links is present in frame " + std::to_string(frame) +
                               " (t = " + kinelab::time_text(points.time_s(frame)) + " s): nothing to draw");
    const auto pane = layout.panes[k].size();
    const double aspect = static_cast<double>(pane.width_px) / pane.height_px;
    const Eigen::Vector2d d = extents[k].hi - extents[k].lo;
    fit_m = std::max(fit_m, std::max(d.x(), d.y() * aspect) * 1.16);  // 8 % margin each side
  }
  FourPaneFigure fig;
  fig.width_m = settings.width_m.value_or(fit_m);
  if (!settings.highlight.empty())
    fig.highlight_legend = "highlighted: " + join(kinelab_draw::highlight_names(settings.highlight));
  if (!settings.trajectory.empty())
    fig.trajectory_legend = settings.trajectory.size() <= 3
                                ? "paths of " + join(settings.trajectory)
                                : "paths of " + std::to_string(settings.trajectory.size()) + " landmarks";
  const std::array<std::optional<kr::Plane>, 4> planes{kr::Plane::sagittal, kr::Plane::frontal, kr::Plane::transverse,
                                                       std::nullopt};
  for (std::size_t k = 0; k < 4; ++k) {
    const kr::Axonometric projection(views[k]);
    const Eigen::Vector2d c = (extents[k].lo + extents[k].hi) / 2;
    // The lab point projecting onto c at depth 0: eq. 3's matrix is orthonormal.
    const Eigen::Vector3d centre =
        settings.zoom_centres ? (*settings.zoom_centres)[k]
                              : Eigen::Vector3d(projection.matrix.transpose() * Eigen::Vector3d(c.x(), c.y(), 0.0));
    const kr::Viewport viewport(views[k], {centre, fig.width_m}, layout.panes[k].size());
    PaneFigure& pane = fig.panes[k];
    pane.title = pane_title(k, settings);
    pane.pane = layout.panes[k].size();
    kinelab_draw::append_frame_lines(points, links, frame, viewport, pane.lines);
    for (const auto& name : settings.trajectory) {  // through every row of the trial
      auto& path = pane.trajectories.emplace_back();
      if (const auto c = points.landmark_index(name))
        for (Eigen::Index f = 0; f + 1 < points.frames(); ++f)
          if (points.has(f, *c) && points.has(f + 1, *c))
            if (const auto seg = viewport.line(points.at(f, *c), points.at(f + 1, *c))) path.push_back(*seg);
    }
    const double trial_from = points.time_s(0), trial_to = points.time_s(points.frames() - 1);
    for (auto& e : kinelab_draw::append_event_marks(points, events, trial_from, trial_to, viewport, pane.marks))
      if (std::none_of(fig.marked_events.begin(), fig.marked_events.end(),
                       [&](const auto& m) { return m.name == e.name && m.time_s == e.time_s; }))
        fig.marked_events.push_back(std::move(e));
    kinelab_draw::viewport_ticks(viewport, 6, 5, pane.x_ticks, pane.y_ticks);
    std::tie(pane.x_label, pane.y_label) = kinelab_draw::axis_titles(planes[k]);
  }
  std::stable_sort(fig.marked_events.begin(), fig.marked_events.end(),
                   [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  return fig;
}

}  // namespace kinelab_four_pane
