#include "stick_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <kinelab/error.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/render/follow.hpp>

namespace kinelab_stick {

namespace kr = kinelab::render;

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

struct ColumnLink {
  Eigen::Index from = -1, to = -1;
  Side side = Side::invalid;
};

// The model's links whose two landmarks the points have.
std::vector<ColumnLink> link_columns(const kinelab::Points3D& points, const kinelab::BodyModel& model) {
  std::vector<ColumnLink> out;
  for (const auto& link : model.links) {
    const auto a = points.landmark_index(link.from), b = points.landmark_index(link.to);
    if (a && b) out.push_back({*a, *b, side_of(link)});
  }
  if (out.empty()) throw kinelab::DataError("the points have none of the landmarks of body model '" + model.name + "'s links");
  return out;
}

Eigen::Index column(const kinelab::Points3D& points, const std::string& landmark, const char* param) {
  const auto c = points.landmark_index(landmark);
  if (!c) throw kinelab::DataError(std::string(param) + ": landmark '" + landmark + "' is not in the points");
  return *c;
}

// The zoom: a fixed centre, the followed landmark's mean over the drawn frames, or the
// centre of every drawn landmark's projection; the width given or the fit's.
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
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto f : sampling.frames)
    for (Eigen::Index l = 0; l < points.landmark_count(); ++l)
      if (points.has(f, l)) {
        const Eigen::Vector2d p = projection.screen(points.at(f, l));
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
  if (!lo.allFinite()) throw kinelab::DataError("no landmark is present in any drawn frame: nothing to draw");
  const double aspect = static_cast<double>(pane.width_px) / pane.height_px;
  const double fit_m = std::max({hi.x() - lo.x(), (hi.y() - lo.y()) * aspect, 0.1}) * 1.08;  // 4 % margin each side
  const Eigen::Vector2d c = (lo + hi) / 2;
  // The lab point projecting onto c at depth 0: eq. 3's matrix is orthonormal.
  const Eigen::Vector3d centre = projection.matrix.transpose() * Eigen::Vector3d(c.x(), c.y(), 0.0);
  return {centre, settings.zoom_width_m.value_or(fit_m)};
}

// Round steps of 1, 2 or 5 times a power of ten, about `target` ticks over [lo, hi].
std::vector<std::pair<double, std::string>> nice_ticks(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) { step = m * mag; break; }
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  std::vector<std::pair<double, std::string>> out;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) {
    const double shown = std::abs(v) < 1e-9 * step ? 0.0 : v;
    out.emplace_back(v, kinelab::fixed_text(shown, decimals));
  }
  return out;
}

void axis_labels(const StickSettings& settings, StickFigure& fig) {
  const std::string& v = settings.view_label;
  if (v == "sagittal plane") { fig.x_label = "X, forward (m)"; fig.y_label = "Y, up (m)"; }
  else if (v == "frontal plane") { fig.x_label = "−Z, to the left (m)"; fig.y_label = "Y, up (m)"; }
  else if (v == "transverse plane") { fig.x_label = "X, forward (m)"; fig.y_label = "−Z, to the left (m)"; }
  else { fig.x_label = "X2, across the view (m)"; fig.y_label = "Y2, up the view (m)"; }
}

}  // namespace

Side side_of(const kinelab::StickLink& link) {
  if (starts_with(link.from, "left_") && starts_with(link.to, "left_")) return Side::left;
  if (starts_with(link.from, "right_") && starts_with(link.to, "right_")) return Side::right;
  return Side::centre;
}

StickFigure build_stick_figure(const kinelab::Points3D& points, const kinelab::BodyModel& model,
                               const Sampling& sampling, const StickSettings& settings, kr::PaneSize pane,
                               const std::function<void(std::size_t)>& on_frame) {
  const kr::Axonometric projection(settings.view);
  const kr::Viewport viewport(settings.view, choose_zoom(points, sampling, settings, projection, pane), pane);
  StickFigure fig;
  fig.pane = pane;
  const auto links = link_columns(points, model);
  for (std::size_t k = 0; k < sampling.frames.size(); ++k) {
    const auto f = sampling.frames[k];
    for (const auto& link : links)
      if (const auto s = viewport.line(points.at(f, link.from), points.at(f, link.to))) fig.links.push_back({*s, link.side});
    ++fig.frames_drawn;
    on_frame(k);
  }
  // Trajectories through every row of the window, not only the drawn ones.
  const auto first = sampling.frames.front(), last = sampling.frames.back();
  for (const auto& name : settings.trajectory) {
    const auto c = column(points, name, "trajectory");
    auto& path = fig.trajectories.emplace_back();
    for (Eigen::Index f = first; f < last; ++f)
      if (const auto s = viewport.line(points.at(f, c), points.at(f + 1, c))) path.push_back(*s);
  }
  const kr::Rect window = viewport.mapping.window_m();
  for (const auto& [v, label] : nice_ticks(window.x_min, window.x_max, 8))
    fig.x_ticks.push_back({viewport.mapping.to_pixel({v, 0.0}).x(), label});
  for (const auto& [v, label] : nice_ticks(window.y_min, window.y_max, 6))
    fig.y_ticks.push_back({viewport.mapping.to_pixel({0.0, v}).y(), label});
  axis_labels(settings, fig);
  return fig;
}

}  // namespace kinelab_stick
