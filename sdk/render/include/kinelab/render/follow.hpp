#pragma once
/// \file
/// Zoom that follows a landmark with a fixed width (Yamada et al. 1987, Fig. 10: the stick
/// pictures zoomed around takeoff): one centre per frame, taken from a Points3D landmark.
///
/// ## Gaps
/// A frame where the landmark is missing (NaN) reuses the last known centre, so the pane
/// holds still through a gap instead of jumping; frames before the landmark is first seen
/// use its first known position. `held[f]` tells which frames were filled so.
/// A landmark the points do not have, or one missing in every frame, is refused.

#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "kinelab/data/points3d.hpp"
#include "kinelab/render/render_export.hpp"
#include "kinelab/render/viewport.hpp"

namespace kinelab::render {

/// The per-frame centres of a followed landmark and the fixed width around them. A plain
/// value (no private layout), filled by the constructor.
struct KINELAB_RENDER_EXPORT LandmarkFollow {
  /// Throws std::invalid_argument when `landmark` is not one of points.landmarks (with a
  /// did-you-mean), is missing in every frame (or there are no frames), or width_m is not
  /// positive and finite.
  LandmarkFollow(const Points3D& points, std::string_view landmark, double width_m);

  std::vector<Eigen::Vector3d> centres_m;  ///< per frame: the centre, lab metres
  std::vector<bool> held;                  ///< per frame: true when the landmark is missing and its centre carried over
  double width_m;                          ///< the fixed width, metres

  /// Number of frames (as in the points).
  Eigen::Index frames() const { return static_cast<Eigen::Index>(centres_m.size()); }
  /// The zoom of frame `f`: its centre and the fixed width. Throws std::out_of_range unless
  /// f is in [0, frames()).
  Zoom zoom(Eigen::Index f) const;
};

}  // namespace kinelab::render
