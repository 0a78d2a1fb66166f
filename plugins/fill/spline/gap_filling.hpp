#pragma once
// Cubic-spline gap filling of 3D trajectories.

#include <cstdint>

#include <kinelab/data/points3d.hpp>

namespace kinelab_fill {

/// What filling did.
struct FillReport {
  std::int64_t filled = 0;       ///< samples filled
  std::int64_t gaps_filled = 0;  ///< gaps (runs of missing frames between two valid frames) filled
  std::int64_t gaps_left = 0;    ///< interior gaps longer than max_gap, left missing
};

/// `points` with every gap of at most `max_gap` missing frames between two valid frames
/// of a landmark filled: per landmark, runs of valid frames joined across such gaps get one
/// natural cubic spline per coordinate (X, Y, Z) with knots at every valid frame of the
/// joined run, evaluated at the missing frames. Longer gaps and missing frames before the
/// first or after the last valid frame stay missing. A filled sample has its position,
/// residual_px NaN and cameras_used 0 (so it can be told from a measured one). A frame
/// counts as missing when any of X, Y, Z is NaN. Uses up to `threads` threads.
kinelab::Points3D fill_gaps(const kinelab::Points3D& points, std::int64_t max_gap, unsigned threads, FillReport& report);

}  // namespace kinelab_fill
