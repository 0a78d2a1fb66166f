#pragma once
/// \file
/// Angles between vectors in 3D space (paper section 5).
///
/// - relative_angle_rad(a, b): the angle between a and b, 0..π (eqs 28–30). The paper
///   builds a frame with X along a and Z along a × b and takes tan⁻¹(Y2 / X2) of b's
///   coordinates; Y2 = |a × b| / |a| and X2 = a·b / |a|, so this is computed as
///   atan2(|a × b|, a·b), which stays accurate near 0 and π where acos(a·b / |a||b|) does not.
/// - projected_angle_rad(a, b, view): the angle of b against a seen from `view` (the paper's r3), −π..π
///   (eqs 21–27): Z along view, Y along view × a (eq. 21), X = Y × Z (eq. 22); with b's
///   coordinates (X2, Y2) in that frame (eq. 26), θ = atan2(Y2, X2) (eq. 27). It is
///   positive when b is counter-clockwise from a about `view` by the right-hand rule, i.e.
///   counter-clockwise as seen looking back along `view` from its tip.
/// - plane_angle_rad(segment, plane, axis): the segment's angle against a lab axis in a lab
///   plane: projected_angle_rad(axis, segment, normal(plane)). The plane's name gives the
///   sense: positive turning from its first axis towards its second, so the normal is
///   first × second: XY → +Z, YZ → +X, ZX → +Y, and the reversed names YX → −Z, ZY → −X,
///   XZ → −Y.
///
/// Undefined cases give nothing (never NaN): a zero vector (norm below kMinVectorNorm),
/// or, for projected angles, a or b parallel to `view` (no component across it, relative
/// to its length, above kMinVectorNorm).

#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "kinelab/math/rotation.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// Vectors shorter than this (in their own unit), or projections shorter than this fraction
/// of the vector, count as zero.
inline constexpr double kMinVectorNorm = 1e-12;

/// The angle between a and b, 0..π (eqs 28–30), or nothing when a or b is zero.
KINELAB_TOOLKIT_EXPORT std::optional<double> relative_angle_rad(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// The angle of b against a seen from `view` (r3), −π..π, counter-clockwise about `view`
/// positive (eqs 21–27); nothing when a vector is zero or a or b is parallel to `view`.
KINELAB_TOOLKIT_EXPORT std::optional<double> projected_angle_rad(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                             const Eigen::Vector3d& view);

/// A lab coordinate plane, named by the two axes it contains in the order that gives the
/// positive sense (see the file comment). Zero is "invalid".
enum class Plane { invalid = 0, XY, YX, YZ, ZY, ZX, XZ };

/// Plane from "XY", "yz", ... (case-insensitive), or nothing.
KINELAB_TOOLKIT_EXPORT std::optional<Plane> parse_plane(std::string_view text);
/// "XY", "YZ", ...
KINELAB_TOOLKIT_EXPORT std::string_view to_string(Plane plane);
/// first axis × second axis: the view direction of plane_angle_rad.
KINELAB_TOOLKIT_EXPORT Eigen::Vector3d plane_normal(Plane plane);
/// True when the lab axis `axis` lies in `plane`.
KINELAB_TOOLKIT_EXPORT bool plane_contains(Plane plane, Axis axis);

/// The angle of `segment` projected on `plane` against `reference` (a vector in the plane,
/// e.g. ±unit_vector(axis)), −π..π: projected_angle_rad(reference, segment, plane_normal(plane)).
KINELAB_TOOLKIT_EXPORT std::optional<double> plane_angle_rad(const Eigen::Vector3d& segment, Plane plane,
                                                         const Eigen::Vector3d& reference);

}  // namespace kinelab::math
