#pragma once
/// \file
/// Elementary rotations, rotation about an arbitrary axis (paper eq. 12) and the hat/vee maps.
///
/// Convention used throughout kinelab::math: a rotation matrix R is *active* and maps
/// coordinates in a rotated (segment) frame to coordinates in the fixed (lab) frame; its
/// columns are the rotated frame's unit axes written in lab coordinates. A positive angle
/// turns counter-clockwise about its axis by the right-hand rule.
///
/// The paper writes *passive* (coordinate-transformation) matrices: its [Θ], [Ψ], [Φ]
/// (eqs 5–7) are the transposes of rotation_about(axis, angle) here, and its eq. 4
/// x = [Φ][Ψ][Θ] X is x = Rᵀ X with R = Rx(Θ) Ry(Ψ) Rx(Φ) (see euler.hpp).

#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// A coordinate axis. Zero is "invalid".
enum class Axis { invalid = 0, x, y, z };

/// 0, 1, 2 for x, y, z; throws kinelab::Error for Axis::invalid.
KINELAB_TOOLKIT_EXPORT int axis_index(Axis axis);
/// The unit vector of `axis` (e_x, e_y or e_z); throws kinelab::Error for Axis::invalid.
KINELAB_TOOLKIT_EXPORT Eigen::Vector3d unit_vector(Axis axis);
/// "X", "Y", "Z" (upper case, as the lab axes are written in configs).
KINELAB_TOOLKIT_EXPORT std::string_view to_string(Axis axis);
/// Axis from "X"/"x", "Y"/"y", "Z"/"z", or nothing.
KINELAB_TOOLKIT_EXPORT std::optional<Axis> parse_axis(std::string_view text);

/// Active elementary rotation by `angle_rad` about `axis`, e.g. about x:
/// [[1, 0, 0], [0, c, −s], [0, s, c]]. The transpose of the paper's eqs 5–7.
KINELAB_TOOLKIT_EXPORT Eigen::Matrix3d rotation_about(Axis axis, double angle_rad);

/// Active rotation by `angle_rad` counter-clockwise about the unit vector `unit_axis`
/// (paper eq. 12, with V θ = 1 − cos θ, eq. 13): R = cos θ I + sin θ [p]× + (1 − cos θ) p pᵀ.
/// `unit_axis` must have norm 1 (not checked beyond a debug assertion).
KINELAB_TOOLKIT_EXPORT Eigen::Matrix3d rotation_about_vector(const Eigen::Vector3d& unit_axis, double angle_rad);

/// The skew-symmetric matrix [v]× with [v]× u = v × u.
KINELAB_TOOLKIT_EXPORT Eigen::Matrix3d hat(const Eigen::Vector3d& v);

/// The vector of the skew-symmetric part of `m`: vee((m − mᵀ) / 2), so vee(hat(v)) = v.
KINELAB_TOOLKIT_EXPORT Eigen::Vector3d vee(const Eigen::Matrix3d& m);

/// True when `r` is a rotation matrix within `tolerance`: ‖rᵀr − I‖_max ≤ tolerance and
/// det r > 0.
KINELAB_TOOLKIT_EXPORT bool is_rotation(const Eigen::Matrix3d& r, double tolerance = 1e-9);

}  // namespace kinelab::math
