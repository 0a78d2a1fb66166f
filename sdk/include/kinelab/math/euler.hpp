#pragma once
/// \file
/// The 12 intrinsic Euler (proper: XYX, ...) and Cardan (Tait–Bryan: XYZ, ...) sequences:
/// angles → rotation matrix, rotation matrix → angles, equivalent solutions and the
/// canonical range.
///
/// Intrinsic sequence "IJK" with angles (α, β, γ): turn about the body's I axis by α, then
/// about the once-turned J axis by β, then about the twice-turned K axis by γ, so
///   R = R_I(α) R_J(β) R_K(γ)      (active, segment → lab; see rotation.hpp).
/// This is scipy.spatial.transform.Rotation.from_euler("IJK", ...) with upper-case
/// (intrinsic) letters.
///
/// The paper's definition (section 4, eqs 4–8): X by Θ, then Y by Ψ, then x by Φ, i.e. the
/// intrinsic sequence XYX with (α, β, γ) = (Θ, Ψ, Φ):
///   R = Rx(Θ) Ry(Ψ) Rx(Φ) = ([Φ][Ψ][Θ])ᵀ           (eqs 4 and 8),
/// whose columns are the segment's unit axes e_x, e_y, e_z (eq. 11). Solved by eqs 15–17:
///   Φ = tan⁻¹(y1 / (x2 y3 − x3 y2)) = tan⁻¹(y1 / z1),  Ψ = cos⁻¹ x1,  Θ = tan⁻¹(−x2 / x3),
/// computed here with atan2 on the same entries (quadrant-correct, and Ψ from
/// atan2(√(x2² + x3²), x1) keeps full precision near 0 and π where cos⁻¹ loses it).
///
/// Canonical range (what matrix_to_euler returns, the same as scipy): α, γ ∈ (−π, π];
/// β ∈ [0, π] for proper Euler sequences and β ∈ [−π/2, π/2] for Cardan sequences.
/// Every rotation has a second solution: (α + π, −β, γ + π) (proper) or
/// (α + π, π − β, γ + π) (Cardan), plus 2π multiples of each angle.
///
/// Gimbal lock: at β = 0 or π (proper) or β = ±π/2 (Cardan) only α ± γ is determined. The
/// first and third angles are computed from matrix entries of size sin β (proper) or cos β
/// (Cardan), so a rounding or measurement error ε in R moves them by about ε / sin β. A
/// rotation is reported as locked when β is within `gimbal_threshold_rad` of a singular
/// value (default kDefaultGimbalThresholdRad = 1e-9 rad: there the angles of an exact
/// matrix are still correct to about 1e-16 / 1e-9 ≈ 1e-7 rad; callers with measured data
/// pass a wider threshold). A locked rotation gets γ = 0 and α carrying the whole turn,
/// as scipy does, so it is still an exact decomposition of R.

#include <array>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "kinelab/math/rotation.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// The 12 intrinsic sequences. Zero is "invalid".
enum class EulerSequence {
  invalid = 0,
  XYX, XYZ, XZX, XZY, YXY, YXZ, YZX, YZY, ZXY, ZXZ, ZYX, ZYZ,
};

/// All 12 sequences, in the order of the enum.
KINELAB_TOOLKIT_EXPORT const std::array<EulerSequence, 12>& all_euler_sequences();
/// "XYX", "XYZ", ...
KINELAB_TOOLKIT_EXPORT std::string_view to_string(EulerSequence sequence);
/// Sequence from "XYX", "xyz", ... (case-insensitive), or nothing.
KINELAB_TOOLKIT_EXPORT std::optional<EulerSequence> parse_euler_sequence(std::string_view text);
/// The three axes in turning order; throws kinelab::Error for invalid.
KINELAB_TOOLKIT_EXPORT std::array<Axis, 3> sequence_axes(EulerSequence sequence);
/// True for proper Euler sequences (first axis = third axis), false for Cardan sequences.
KINELAB_TOOLKIT_EXPORT bool is_proper_euler(EulerSequence sequence);

/// Default gimbal-lock threshold, rad (see the file comment).
inline constexpr double kDefaultGimbalThresholdRad = 1e-9;

/// R = R_I(α) R_J(β) R_K(γ) for `angles_rad` = (α, β, γ).
KINELAB_TOOLKIT_EXPORT Eigen::Matrix3d euler_to_matrix(EulerSequence sequence, const Eigen::Vector3d& angles_rad);

/// The angles of a rotation matrix.
struct EulerAngles {
  Eigen::Vector3d angles_rad = Eigen::Vector3d::Zero();  ///< (α, β, γ) in the canonical range
  bool gimbal_lock = false;  ///< β within the threshold of a singular value: α, γ not unique
  double singularity_distance_rad = 0.0;  ///< |β − nearest singular value of β|
};

/// The canonical angles of rotation matrix `r` (eqs 15–17 for XYX; atan2 for all).
/// `r` should be a rotation (orthonormal, det +1); it is not re-orthonormalised.
/// Throws kinelab::Error for an invalid sequence.
KINELAB_TOOLKIT_EXPORT EulerAngles matrix_to_euler(EulerSequence sequence, const Eigen::Matrix3d& r,
                                               double gimbal_threshold_rad = kDefaultGimbalThresholdRad);

/// The other solution of the same rotation: (α + π, −β, γ + π) for proper sequences,
/// (α + π, π − β, γ + π) for Cardan sequences (not wrapped).
KINELAB_TOOLKIT_EXPORT Eigen::Vector3d equivalent_euler(EulerSequence sequence, const Eigen::Vector3d& angles_rad);

/// The same rotation's angles brought into the canonical range (angle arithmetic only,
/// so angles of a locked rotation are kept as they are, only wrapped).
KINELAB_TOOLKIT_EXPORT Eigen::Vector3d canonical_euler(EulerSequence sequence, const Eigen::Vector3d& angles_rad);

/// `angle_rad` wrapped to (−π, π].
KINELAB_TOOLKIT_EXPORT double wrap_to_pi(double angle_rad);

}  // namespace kinelab::math
