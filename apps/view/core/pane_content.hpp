#pragma once
// What one pane of the viewer shows, as the render plugins' stick picture (StickPicture,
// plugins/render/common): the shown frame's links projected, zoomed and clipped by the
// pane's Viewport (eq. 3, Cohen–Sutherland), each on its body side, the picked ones
// highlighted; with the trajectories on, every landmark's path through the trial; and the
// frame's landmarks (a points file without a model has no links to draw). The window paints
// it with render.stick's own Context2D item, so the pane's lines are the pipeline's.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <kinelab/render/viewport.hpp>

#include "scene.hpp"
#include "stick_picture.hpp"

namespace kinelab_view {

struct PaneContent {
  kinelab_draw::StickPicture picture;      ///< links, paths; no ticks, axis titles or marks
  std::vector<Eigen::Vector2d> landmarks;  ///< the frame's landmarks inside the pane, pane pixels (y down)
};

/// Fills `out` (its vectors are reused) for frame `frame` of `scene` in `viewport`;
/// `selection` are indices of scene.links. A frame outside the points shows nothing.
void fill_pane_content(const Scene& scene, const kinelab::render::Viewport& viewport, Eigen::Index frame,
                       bool trajectories, const std::vector<std::size_t>& selection, PaneContent& out);

}  // namespace kinelab_view
