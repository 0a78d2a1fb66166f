#pragma once
// What the viewer shows: the 3D points, their events and the body model's stick links (the
// pictures' links; a points file opened without a model shows its landmarks only).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <kinelab/data/body_model.hpp>
#include <kinelab/data/points3d.hpp>
#include <kinelab/data/series.hpp>
#include <kinelab/render/viewport.hpp>

namespace kinelab_view {

/// A stick link resolved to the points' landmark columns.
struct Link {
  Eigen::Index from = -1, to = -1;  ///< landmark columns in the points
  std::string from_name, to_name;   ///< landmark names
  std::string colour;               ///< "#rrggbb" or empty
};

struct Scene {
  kinelab::Points3D points;
  kinelab::EventList events;
  std::optional<kinelab::BodyModel> model;
  std::string title;         ///< shown in the window title (the run folder or file)
  std::string source;        ///< the points file the scene came from
  std::vector<Link> links;   ///< the model's links whose two landmarks the points have

  /// Fills `links` from the model (links naming landmarks the points lack are left out).
  void resolve_links();
  /// A link's text: "left_hip–left_knee".
  static std::string link_name(const Link& link);
};

/// The two links "from-to,from-to" names (landmark pairs, either order), as indices of
/// `scene.links`. Throws std::invalid_argument naming the text that is not a link.
std::pair<std::size_t, std::size_t> links_by_names(const Scene& scene, const std::string& pair);

/// The zoom that shows every frame of the points from `view` in a pane of `pane`'s aspect,
/// with a 10 % margin (the whole trial fits: the figure does not jump while playing).
/// Throws std::invalid_argument when no landmark is present in any frame.
kinelab::render::Zoom fit_zoom(const kinelab::Points3D& points, const kinelab::render::View& view,
                               kinelab::render::PaneSize pane);

}  // namespace kinelab_view
