#pragma once
// The computation behind metric.euler: per-frame segment frames (paper eqs 9–11), Euler
// angles (eqs 15–17 or any intrinsic sequence), continuity, interpolation of singular
// frames, and the two angular velocities (eq. 18 and Rᵀ Ṙ).
#include <array>
#include <vector>

#include <Eigen/Core>

#include <kinelab/data/points3d.hpp>
#include <kinelab/math/angle_series.hpp>
#include <kinelab/math/euler.hpp>

namespace kinelab_euler {

/// How to compute.
struct SegmentEulerOptions {
  kinelab::math::EulerSequence sequence = kinelab::math::EulerSequence::XYX;  ///< intrinsic sequence
  bool unwrap = true;                   ///< continuous angles (true) or the canonical range (false)
  double mass_centre_ratio = 0.5;       ///< frame origin: fraction of the length from proximal
  double singular_threshold_rad = 0.0;  ///< parallel axes / gimbal lock within this are singular
};

/// Landmark columns in the Points3D.
struct SegmentColumns {
  Eigen::Index proximal = -1;           ///< segment's proximal landmark
  Eigen::Index distal = -1;             ///< segment's distal landmark
  Eigen::Index adjacent_proximal = -1;  ///< adjacent segment's proximal landmark
  Eigen::Index adjacent_distal = -1;    ///< adjacent segment's distal landmark
};

/// Per-frame results; rows are frames, NaN where there is no value.
struct SegmentEulerResult {
  Eigen::MatrixXd angles_rad;          ///< frames × 3: (α, β, γ) = (Θ, Ψ, Φ) for XYX
  Eigen::MatrixXd omega_euler_rad_s;   ///< frames × 3: eq. 18, segment frame
  Eigen::MatrixXd omega_matrix_rad_s;  ///< frames × 3: vee(Rᵀ Ṙ), segment frame
  Eigen::MatrixXd origin_m;            ///< frames × 3: the frame origin (mass centre), lab
  std::vector<kinelab::math::SampleStatus> status;  ///< per frame
  Eigen::Index undefined_frames = 0;   ///< frames whose segment frame is undefined (parallel, zero length)
  Eigen::Index locked_frames = 0;      ///< frames in gimbal lock
  Eigen::Index present_frames = 0;     ///< frames with all four landmarks
};

/// Computes everything for one segment (see metric.euler's documentation).
SegmentEulerResult segment_euler(const kinelab::Points3D& points, const SegmentColumns& columns,
                                 const SegmentEulerOptions& options);

}  // namespace kinelab_euler
