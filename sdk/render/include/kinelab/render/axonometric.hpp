#pragma once
/// \file
/// The paper's axonometric (parallel, no perspective) projection of the stick pictures
/// (Yamada et al. 1987, section 3, eqs 1-3), and the three fixed planes as named views.
///
/// ## The equations, as printed
/// The viewpoint is moved from the side of the body by φ left-right and θ up-down: the
/// coordinates wanted are those in the frame O-xyz obtained by turning O-XYZ by φ about Y
/// and then by −θ about (the turned) x.
///   eq. 1 (φ about Y):   (X1, Y1, Z1)ᵀ = [ cosφ 0 −sinφ ; 0 1 0 ; sinφ 0 cosφ ] (X, Y, Z)ᵀ
///   eq. 2 (−θ about x):  (X2, Y2, Z2)ᵀ = [ 1 0 0 ; 0 cosθ −sinθ ; 0 sinθ cosθ ] (X1, Y1, Z1)ᵀ
///   eq. 3 (eq. 2 · eq. 1):
///        [ X2 ]   [  cosφ          0      −sinφ       ] [ X ]
///        [ Y2 ] = [ −sinθ sinφ   cosθ   −sinθ cosφ    ] [ Y ]
///        [ Z2 ]   [  cosθ sinφ   sinθ    cosθ cosφ    ] [ Z ]
/// The picture is (X2, Y2): X2 to the right of the screen, Y2 up. Both matrices are
/// orthonormal with determinant +1 (rotations), so lengths parallel to the screen are kept.
///
/// ## Where the viewer is (not printed in the paper; what follows from eq. 3)
/// In kinelab's right-handed lab frame (points3d.hpp: X forward, Y up, Z to the runner's
/// right), a picture with X2 right and Y2 up is the true, unmirrored view of an observer on
/// the +Z2 side, looking along −Z2. The direction towards that observer is the third row of
/// eq. 3, d = (cosθ sinφ, sinθ, cosθ cosφ): φ = θ = 0 looks from +Z (the runner's right),
/// φ > 0 swings the viewpoint towards +X (the front), θ > 0 raises it. `depth_m` is Z2:
/// larger is nearer the viewer (a painter draws in increasing Z2).
/// Consequence: the paper's Fig. 8 views (θ = −45° and −90°) are seen from below in this
/// frame; they are views from above only in a left-handed frame (Z to the runner's left).
/// The paper states neither its handedness nor the viewer's side; the code keeps eq. 3
/// exactly as printed, and the named views below are chosen in kinelab's frame.
///
/// ## The fixed planes (paper Fig. 3: sagittal = XY, frontal = YZ, transverse = XZ)
///   | view       | φ     | θ     | seen from             | screen right | screen up |
///   | sagittal   | 0°    | 0°    | +Z (runner's right)   | +X           | +Y        |
///   | frontal    | +90°  | 0°    | +X (in front)         | −Z           | +Y        |
///   | transverse | 0°    | +90°  | +Y (above)            | +X           | −Z        |
/// (The paper's Fig. 8 second view, φ = 0°, θ = −90°, is the transverse plane with screen up
/// = +Z: the same plane seen from below.)

#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "kinelab/render/render_export.hpp"

namespace kinelab::render {

/// A viewpoint of the axonometric projection: φ about Y, then −θ about x (eq. 3), radians.
struct KINELAB_RENDER_EXPORT View {
  double phi_rad = 0.0;    ///< φ: turn about Y (left-right), radians
  double theta_rad = 0.0;  ///< θ: turn about x (up-down), radians; the frame turns by −θ

  /// The view from angles in degrees (the unit of the paper's figures and of configs).
  static View from_degrees(double phi_deg, double theta_deg);
};

/// The paper's three fixed planes (Fig. 3). Zero is "not a plane".
enum class Plane {
  invalid = 0,  ///< not a plane
  sagittal,     ///< the XY plane, seen along Z
  frontal,      ///< the YZ plane, seen along X
  transverse,   ///< the XZ plane, seen along Y
};

/// The named view of a fixed plane (table in the file comment); throws std::invalid_argument
/// for Plane::invalid.
KINELAB_RENDER_EXPORT View plane_view(Plane plane);
/// "sagittal", "frontal", "transverse" (lower case) -> the plane; nullopt for any other text.
KINELAB_RENDER_EXPORT std::optional<Plane> plane_from_name(std::string_view name);
/// The lower-case name of a plane ("invalid" for Plane::invalid).
KINELAB_RENDER_EXPORT std::string_view plane_name(Plane plane);

/// Eq. 1: lab (X, Y, Z) -> (X1, Y1, Z1), the frame turned by φ about Y.
KINELAB_RENDER_EXPORT Eigen::Matrix3d rotation_about_y(double phi_rad);
/// Eq. 2: (X1, Y1, Z1) -> (X2, Y2, Z2), the frame turned by −θ about x.
KINELAB_RENDER_EXPORT Eigen::Matrix3d rotation_about_x(double theta_rad);
/// Eq. 3: lab (X, Y, Z) -> (X2, Y2, Z2), written out term by term as printed (equal to
/// rotation_about_x(θ) · rotation_about_y(φ) to rounding).
KINELAB_RENDER_EXPORT Eigen::Matrix3d axonometric_matrix(const View& view);

/// The projection of one view, with eq. 3's matrix computed once for many points. A plain
/// value: its two members are the whole of it (no private layout); set them through the
/// constructor, which keeps `matrix` equal to eq. 3 of `view`.
struct KINELAB_RENDER_EXPORT Axonometric {
  /// Throws std::invalid_argument when φ or θ is not finite.
  explicit Axonometric(const View& view);

  View view;               ///< the view this projection was made for
  Eigen::Matrix3d matrix;  ///< eq. 3's matrix of `view`: lab (X, Y, Z) -> (X2, Y2, Z2)

  /// (X2, Y2, Z2) of a lab point, in the point's unit (metres in kinelab).
  Eigen::Vector3d rotate(const Eigen::Vector3d& xyz_m) const { return matrix * xyz_m; }
  /// Screen coordinates (X2, Y2) of a lab point: X2 right, Y2 up, metres.
  Eigen::Vector2d screen(const Eigen::Vector3d& xyz_m) const { return matrix.topRows<2>() * xyz_m; }
  /// Depth Z2 of a lab point, metres: larger is nearer the viewer (see the file comment).
  double depth(const Eigen::Vector3d& xyz_m) const { return matrix.row(2).dot(xyz_m); }
  /// The unit vector from the scene towards the viewer, in the lab frame (eq. 3's third row).
  Eigen::Vector3d towards_viewer() const { return matrix.row(2).transpose(); }
};

}  // namespace kinelab::render
