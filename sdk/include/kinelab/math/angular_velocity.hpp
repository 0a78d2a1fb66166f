#pragma once
/// \file
/// Angular velocity of a segment from Euler-angle derivatives (paper eqs 18–19) and from
/// the rotation matrices (ω̂ = Rᵀ Ṙ).
///
/// Frame. Both give ω in the *segment's own (moving) frame* x, y, z. Derivation for an
/// intrinsic sequence R = R_I(α) R_J(β) R_K(γ):
///   Rᵀ Ṙ = [ω]×  with  ω = α̇ (R_J(β) R_K(γ))ᵀ e_I + β̇ R_K(γ)ᵀ e_J + γ̇ e_K,
/// i.e. ω = [π](α, β, γ) · (α̇, β̇, γ̇)ᵀ with the columns of [π] as written. For the paper's
/// XYX sequence (Θ, Ψ, Φ) this is exactly the paper's eq. 19:
///   [π] = [[cos Ψ, 0, 1], [sin Ψ sin Φ, cos Φ, 0], [sin Ψ cos Φ, −sin Φ, 0]],
/// so the paper's (Wx, Wy, Wz) of eq. 18 are body-frame components (the frame of eq. 4's
/// x, y, z), not lab-frame ones. The lab-frame vector is R ω.
///
/// Differentiation. Angles and matrix entries are differentiated by
/// kinelab::math::central_difference (central differences, step h = 1/fps; second-order
/// one-sided differences at the ends of every run of valid samples; see
/// central_difference.hpp). The truncation error is h²/6 · f''' for interior samples and
/// h²/3 · f''' at run ends, per differentiated signal. For the matrix route the
/// differenced Ṙ is not exactly Rᵀ-skew, so ω = vee(Rᵀ Ṙ) takes its skew-symmetric part;
/// an entry-wise error E in Ṙ moves ω by at most ‖E‖_F / √2.

#include <vector>

#include <Eigen/Core>

#include "kinelab/math/euler.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// The matrix [π] mapping Euler-angle rates to the body-frame angular velocity, for any
/// intrinsic sequence (eq. 19 for XYX; see the file comment).
KINELAB_TOOLKIT_EXPORT Eigen::Matrix3d euler_rate_matrix(EulerSequence sequence, const Eigen::Vector3d& angles_rad);

/// Body-frame angular velocity from angles and their rates (eq. 18), rad/s.
KINELAB_TOOLKIT_EXPORT Eigen::Vector3d angular_velocity_from_euler_rates(EulerSequence sequence,
                                                                     const Eigen::Vector3d& angles_rad,
                                                                     const Eigen::Vector3d& rates_rad_s);

/// Body-frame angular velocity vee(Rᵀ Ṙ) from a rotation and its time derivative, rad/s.
KINELAB_TOOLKIT_EXPORT Eigen::Vector3d angular_velocity_from_rotation_rate(const Eigen::Matrix3d& r,
                                                                       const Eigen::Matrix3d& r_dot);

/// Body-frame angular velocity of a sampled rotation series (one matrix per frame, `step_s`
/// apart), rad/s: Ṙ by central differences of every entry, then vee(Rᵀ Ṙ). Frames whose
/// matrix has a NaN split the series; they, and runs of a single frame, give NaN.
KINELAB_TOOLKIT_EXPORT std::vector<Eigen::Vector3d> angular_velocity_series(const std::vector<Eigen::Matrix3d>& r,
                                                                        double step_s);

}  // namespace kinelab::math
