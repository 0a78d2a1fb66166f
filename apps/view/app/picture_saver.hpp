#pragma once
// Saving the current view as the pipeline draws it: the stock renderers, run through the
// host's plugin registry, with what the window shows at the shown frame. In four-pane mode
// render.four_pane (the three planes and the free view at that instant, each pane centred where
// the window's is, the free view's φ/θ); with the free view alone render.stick (the view's φ/θ,
// its zoom, the frame's time as both `from` and `to`: one stick figure). Either way the
// trajectories when they are on (every landmark's path through the trial) and the picked links
// as the renderers' `highlight`. The file is the pipeline's own picture, not a screenshot: the
// stick drawing code lives in the render plugins, and running them is how the viewer shares it.
#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <kinelab/render/viewport.hpp>

#include "plugin_stage.hpp"
#include "scene.hpp"

namespace kinelab_view {

struct SavedView {
  kinelab::render::View view;  ///< the free view
  kinelab::render::Zoom zoom;  ///< the free pane's zoom
  Eigen::Index frame = 0;
  int width_px = 1600, height_px = 900;  ///< the free pane's size, or the four panes' grid's
  bool four_panes = false;
  std::array<kinelab::render::Zoom, 4> pane_zooms;  ///< sagittal, frontal, transverse, free (four panes)
  bool trajectories = false;
  std::vector<std::pair<std::string, std::string>> highlight;  ///< picked links by their landmarks
};

/// The plugin and parameters (less `file`/`svg`) that draw `saved`: render.four_pane with
/// `at` the frame's time, `phi_deg`/`theta_deg`, `zoom_centres` the panes' zoom centres and
/// `width_m` the widest pane's width (render.four_pane draws every pane at one scale), or
/// render.stick with the free view; `trajectory` every landmark of the model the points have
/// (render.stick: `trajectory_over: trial`), `highlight` the picked links.
std::pair<std::string, ParamValues> picture_params(const Scene& scene, const SavedView& saved);

/// Writes `target` (.png, or .svg for the vector picture) atomically: the plugin writes into
/// a temporary folder beside it, the file is then renamed into place. Throws kinelab::Error
/// (no model: the renderers draw the model's links; an extension that is neither).
void save_view_picture(const Scene& scene, const SavedView& saved, const std::filesystem::path& target);

}  // namespace kinelab_view
