#pragma once
/// \file
/// Joint angles by the joint coordinate system of Grood & Suntay (1983), as recommended by
/// the ISB (Wu et al. 2002 for the hip; Grood & Suntay for the knee).
///
/// Both segment frames follow the ISB axes: x anterior, y along the segment towards its
/// proximal end (superior), z to the right. For a joint between a proximal frame P and a
/// distal frame D (columns: unit axes in lab coordinates):
///   e1 = P_z (fixed in the proximal segment: flexion–extension axis),
///   e3 = D_y (fixed in the distal segment: its long axis, axial rotation),
///   e2 = e3 × e1 / |e3 × e1| (the floating axis: ab/adduction).
/// The three angles (rad):
///   α (about e1) = atan2(e2 · P_y, e2 · P_x),
///   β (about e2) = atan2(e3 · e1, |e3 × e1|),   β ∈ [−π/2, π/2],
///   γ (about e3) = atan2(e2 · D_z, e2 · D_x),
/// which equal the intrinsic Cardan ZXY angles of Pᵀ D (D = P Rz(α) Rx(β) Ry(γ)). They are
/// undefined when e1 ∥ e3 (β = ±π/2): sin∠(e1, e3) ≤ sin(threshold).
/// Clinical names and signs (flexion, adduction, internal rotation positive) depend on the
/// joint and side; metric.joint_angles applies them.

#include <optional>

#include <Eigen/Core>

#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// (α, β, γ) of the Grood & Suntay joint coordinate system, or nothing when e1 ∥ e3
/// within `singular_threshold_rad` (at least 1e-12 rad).
KINELAB_TOOLKIT_EXPORT std::optional<Eigen::Vector3d> grood_suntay_angles(const Eigen::Matrix3d& proximal_axes,
                                                                      const Eigen::Matrix3d& distal_axes,
                                                                      double singular_threshold_rad);

}  // namespace kinelab::math
