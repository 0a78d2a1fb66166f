#include "scene.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <kinelab/render/axonometric.hpp>

namespace kinelab_view {

void Scene::resolve_links() {
  links.clear();
  if (!model) return;
  for (const auto& l : model->links) {
    const auto a = points.landmark_index(l.from), b = points.landmark_index(l.to);
    if (a && b) links.push_back({*a, *b, l.from, l.to, l.colour});
  }
}

std::string Scene::link_name(const Link& link) { return link.from_name + "\u2013" + link.to_name; }

std::pair<std::size_t, std::size_t> links_by_names(const Scene& scene, const std::string& pair) {
  const auto find = [&](const std::string& text) -> std::size_t {
    const auto dash = text.find('-');
    const std::string a = text.substr(0, dash), b = dash == std::string::npos ? "" : text.substr(dash + 1);
    for (std::size_t i = 0; i < scene.links.size(); ++i) {
      const Link& l = scene.links[i];
      if ((l.from_name == a && l.to_name == b) || (l.from_name == b && l.to_name == a)) return i;
    }
    throw std::invalid_argument("--pick: no link " + text + " in the model (give landmark-landmark)");
  };
  const auto comma = pair.find(',');
  if (comma == std::string::npos) throw std::invalid_argument("--pick: give two links, A-B,C-D");
  return {find(pair.substr(0, comma)), find(pair.substr(comma + 1))};
}

kinelab::render::Zoom fit_zoom(const kinelab::Points3D& points, const kinelab::render::View& view,
                               kinelab::render::PaneSize pane) {
  const kinelab::render::Axonometric projection(view);
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  for (Eigen::Index f = 0; f < points.frames(); ++f)
    for (Eigen::Index l = 0; l < points.landmark_count(); ++l) {
      if (!points.has(f, l)) continue;
      const Eigen::Vector2d s = projection.screen(points.at(f, l));
      lo_x = std::min(lo_x, s.x()), hi_x = std::max(hi_x, s.x());
      lo_y = std::min(lo_y, s.y()), hi_y = std::max(hi_y, s.y());
    }
  if (!(lo_x <= hi_x)) throw std::invalid_argument("no landmark is present in any frame: nothing to show");
  const double aspect = static_cast<double>(pane.width_px) / std::max(1, pane.height_px);
  const double width = std::max({hi_x - lo_x, (hi_y - lo_y) * aspect, 0.1}) * 1.1;
  // The lab point whose projection is the box's centre, at depth 0: eq. 3's matrix is a
  // rotation, so its transpose is its inverse.
  const Eigen::Vector3d centre_screen(0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y), 0.0);
  return {projection.matrix.transpose() * centre_screen, width};
}

}  // namespace kinelab_view
