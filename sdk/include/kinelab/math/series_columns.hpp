#pragma once
/// \file
/// Building a SeriesSet column by column on the time base of the 3D points it describes.

#include <Eigen/Core>

#include "kinelab/data/points3d.hpp"
#include "kinelab/data/series.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// An empty SeriesSet on the time base of `points` (fps, t0_s, first_frame) with
/// `points.frames()` rows and no columns yet.
KINELAB_TOOLKIT_EXPORT SeriesSet series_on_time_base(const Points3D& points);

/// Appends column `info` with `values` to `set`. Throws kinelab::Error when the lengths differ.
KINELAB_TOOLKIT_EXPORT void append_series(SeriesSet& set, SeriesInfo info, const Eigen::VectorXd& values);

}  // namespace kinelab::math
