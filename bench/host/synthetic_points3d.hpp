#pragma once
/// \file
/// The benchmark's synthetic 3D trajectories, shared by the bench input plugin and the
/// benchmark itself (which times one deep copy of the same object).

#include <kinelab/data/points3d.hpp>

namespace kinelab::bench {

/// Frames of the benchmark's Points3D (issue 2: 100 000 frames).
inline constexpr Eigen::Index kBenchFrames = 100000;
/// Landmarks of the benchmark's Points3D (issue 2: 40 landmarks).
inline constexpr Eigen::Index kBenchLandmarks = 40;

/// A `frames` × `landmarks` Points3D at `fps`: landmark l moves forward at 8 m/s with a
/// vertical oscillation of 0.1·(1 + l/landmarks) m at 1.5 Hz and a lateral offset of 0.02·l m;
/// residual 0.5 px, 2 cameras for every point. Deterministic, no missing points.
Points3D make_synthetic_points3d(Eigen::Index frames, Eigen::Index landmarks, double fps);

}  // namespace kinelab::bench
