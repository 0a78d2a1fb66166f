#pragma once
/// \file
/// Orthonormal segment frames from landmark positions.
///
/// The paper's frame (section 4, Fig. 5, eqs 9–11): for segment i with proximal and distal
/// landmarks and its adjacent segment i−1,
///   y_i = proximal − distal          (long axis, pointing from distal to proximal;
///                                     the same rule gives y_{i−1} for the adjacent segment)
///   dz  = y_i × y_{i−1}              (eq. 9: normal of the plane of the two segments)
///   dx  = y_i × dz                   (eq. 10)
///   e_x = dx/|dx|, e_y = y_i/|y_i|, e_z = dz/|dz|   (eq. 11)
/// (so x = y × z and x, y, z are right-handed); origin at the mass centre,
/// proximal + mass_centre_ratio · (distal − proximal).
///
/// The frame is undefined when a segment has (near) zero length or the two long axes are
/// (anti)parallel. Parallel means sin∠(y_i, y_{i−1}) ≤ sin(parallel_threshold_rad); the
/// threshold is never taken below kMinParallelThresholdRad so that vectors parallel up to
/// rounding are caught.

#include <optional>

#include <Eigen/Core>

#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// A segment length below this is treated as zero, metres.
inline constexpr double kMinSegmentLengthM = 1e-9;
/// Smallest parallel threshold used, rad (rounding level of unit-vector cross products).
inline constexpr double kMinParallelThresholdRad = 1e-12;

/// An orthonormal frame attached to a segment.
struct SegmentFrame {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< columns e_x, e_y, e_z in lab coordinates (R: segment → lab)
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();   ///< origin in lab coordinates, metres
};

/// Why a frame could or could not be built. Zero is "invalid".
enum class FrameStatus {
  invalid = 0,
  ok,           ///< frame built
  zero_length,  ///< a segment (or a reference vector) has zero length
  parallel,     ///< the long axis and the reference are (anti)parallel: the normal is undefined
};

/// A frame or the reason there is none.
struct SegmentFrameResult {
  FrameStatus status = FrameStatus::invalid;  ///< ok when `frame` is valid
  SegmentFrame frame;                         ///< valid only when status == ok
  double sin_angle = 0.0;                     ///< sin of the angle between the two long axes (or y and the reference)
};

/// The paper's segment frame (eqs 9–11, see the file comment). Positions in metres;
/// `mass_centre_ratio` is the mass centre's distance from the proximal end as a fraction of
/// the segment length.
KINELAB_TOOLKIT_EXPORT SegmentFrameResult paper_segment_frame(const Eigen::Vector3d& proximal_m,
                                                          const Eigen::Vector3d& distal_m,
                                                          const Eigen::Vector3d& adjacent_proximal_m,
                                                          const Eigen::Vector3d& adjacent_distal_m,
                                                          double mass_centre_ratio,
                                                          double parallel_threshold_rad);

/// A frame with y along `long_axis` and z along the part of `z_reference` perpendicular
/// to it, x = y × z (right-handed), origin `origin_m`. Undefined when either vector has zero
/// length or they are parallel within `parallel_threshold_rad` (see the file comment).
/// Used for the joint-coordinate-system frames (ISB: y along the segment, z to the right).
KINELAB_TOOLKIT_EXPORT SegmentFrameResult frame_from_y_and_z_reference(const Eigen::Vector3d& long_axis,
                                                                   const Eigen::Vector3d& z_reference,
                                                                   const Eigen::Vector3d& origin_m,
                                                                   double parallel_threshold_rad);

}  // namespace kinelab::math
