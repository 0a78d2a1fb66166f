#include "pane_content.hpp"

#include <algorithm>

#include "body_lines.hpp"

namespace kinelab_view {

void fill_pane_content(const Scene& scene, const kinelab::render::Viewport& viewport, Eigen::Index frame,
                       bool trajectories, const std::vector<std::size_t>& selection, PaneContent& out) {
  auto& pic = out.picture;
  pic.pane = viewport.mapping.pane;
  pic.links.clear();
  out.landmarks.clear();
  const auto& pts = scene.points;
  pic.trajectories.resize(trajectories ? static_cast<std::size_t>(pts.landmark_count()) : 0);
  for (Eigen::Index l = 0; l < static_cast<Eigen::Index>(pic.trajectories.size()); ++l) {
    auto& path = pic.trajectories[static_cast<std::size_t>(l)];
    path.clear();
    for (Eigen::Index f = 1; f < pts.frames(); ++f)
      if (pts.has(f - 1, l) && pts.has(f, l))
        if (const auto seg = viewport.line(pts.at(f - 1, l), pts.at(f, l))) path.push_back(*seg);
  }
  pic.frames_drawn = 0;
  if (frame < 0 || frame >= pts.frames()) return;
  pic.frames_drawn = 1;
  for (std::size_t i = 0; i < scene.links.size(); ++i) {
    const Link& k = scene.links[i];
    if (!pts.has(frame, k.from) || !pts.has(frame, k.to)) continue;
    const auto seg = viewport.line(pts.at(frame, k.from), pts.at(frame, k.to));
    if (!seg) continue;
    const bool picked = std::find(selection.begin(), selection.end(), i) != selection.end();
    pic.links.push_back({*seg, kinelab_draw::side_of({k.from_name, k.to_name, k.colour}), picked});
  }
  const double w = viewport.mapping.pane.width_px, h = viewport.mapping.pane.height_px;
  for (Eigen::Index l = 0; l < pts.landmark_count(); ++l) {
    if (!pts.has(frame, l)) continue;
    const Eigen::Vector2d px = viewport.to_pixel(pts.at(frame, l));
    if (px.x() >= 0 && px.y() >= 0 && px.x() <= w && px.y() <= h) out.landmarks.push_back(px);
  }
}

}  // namespace kinelab_view
