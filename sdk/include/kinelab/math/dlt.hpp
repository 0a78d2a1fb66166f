#pragma once
/// \file
/// Direct linear transformation (DLT, Abdel-Aziz & Karara 1971): camera calibration from
/// control points, projection, lens distortion, and multi-camera triangulation. This is the
/// paper's step 2 (Yamada et al. 1987: the 11 coefficients of each camera from known control
/// points, then each landmark's X, Y, Z from two or more cameras); the equations below are
/// Abdel-Aziz & Karara's (the paper's eqs 1-2 are its stick-picture rotations, not the DLT).
///
/// ## The 11-parameter model
///   u = (L1 X + L2 Y + L3 Z + L4) / (L9 X + L10 Y + L11 Z + 1)
///   v = (L5 X + L6 Y + L7 Z + L8) / (L9 X + L10 Y + L11 Z + 1)
/// i.e. the 3x4 projection matrix P = [L1 L2 L3 L4; L5 L6 L7 L8; L9 L10 L11 1] with
/// (u, v, 1)ᵀ ~ P (X, Y, Z, 1)ᵀ. u, v are pixels in the frame of the image points the
/// camera was calibrated with (kinelab: origin top-left, v down); X, Y, Z are in the unit of
/// the control points (kinelab stores metres).
///
/// ## Solving (calibrate_dlt)
/// Hartley normalisation (Hartley & Zisserman 2003, alg. 4.2): object points are shifted to
/// their centroid and scaled so their mean distance from it is √3, image points likewise to
/// √2. The homogeneous system A p = 0 (2 rows per point, 12 unknowns) is solved by SVD (the
/// right singular vector of the smallest singular value) and de-normalised, P = T₂⁻¹ P̃ T₃,
/// then divided by P34. Because of the normalisation, control points in m, cm or mm give the
/// same coefficients (up to the unit change) to rounding. The condition number reported is
/// σ₁/σ₁₁ of the normalised A: σ₁₂ is ≈ 0 for a consistent system, and σ₁₁ ≈ 0 means the
/// solution is not determined by the data.
///
/// ## The 16-parameter model (lens terms L12..L16)
/// The 11 coefficients give the ideal (pinhole) pixel (uᵢ, vᵢ). Lens distortion maps it to
/// the observed pixel (u, v) with the Brown–Conrady model in normalised coordinates:
///   principal point  u₀ = (L1 L9 + L2 L10 + L3 L11) / D²,  v₀ = (L5 L9 + L6 L10 + L7 L11) / D²,
///                    D² = L9² + L10² + L11²
///   principal distances  d_u = √((L1² + L2² + L3²)/D² − u₀²),
///                        d_v = √((L5² + L6² + L7²)/D² − v₀²)
///   ξ = (uᵢ − u₀)/d_u,  η = (vᵢ − v₀)/d_v,  r² = ξ² + η²
///   ξ' = ξ (1 + L12 r² + L13 r⁴ + L14 r⁶) + 2 L15 ξ η + L16 (r² + 2 ξ²)
///   η' = η (1 + L12 r² + L13 r⁴ + L14 r⁶) + L15 (r² + 2 η²) + 2 L16 ξ η
///   u = u₀ + d_u ξ',  v = v₀ + d_v η'
/// (u₀, v₀, d_u, d_v are the DLT principal point and principal distances, functions of L1..L11
/// only, so no extra numbers need storing.) For a camera without skew this is exactly
/// OpenCV's distortion model with K = [d_u 0 u₀; 0 d_v v₀] and distCoeffs (k1, k2, p1, p2, k3)
/// = (L12, L13, L15, L16, L14); the coefficients are dimensionless and independent of the
/// object unit. Projection is explicit; undistortion (observed → ideal) is solved by
/// Newton's method. calibrate_dlt with 16 parameters starts from the 11-parameter solution
/// with zero lens terms and minimises the pixel reprojection error over all 16 parameters
/// (Levenberg–Marquardt, exact Jacobian by forward automatic differentiation, the 11 linear
/// ones expressed in the normalised frames so the problem is scaled well).
///
/// ## Triangulation (triangulate_point, triangulate_tracks)
/// For one point and every camera c that sees it at (u, v) (lens-corrected first for
/// 16-parameter cameras), the two linear DLT equations (Abdel-Aziz & Karara 1971)
///   (L1 − u L9) X + (L2 − u L10) Y + (L3 − u L11) Z = u − L4
///   (L5 − v L9) X + (L6 − v L10) Y + (L7 − v L11) Z = v − L8
/// are stacked (a camera whose lens correction fails is left out), each camera's pair
/// multiplied by √w_c, and solved by least squares (3x3
/// normal equations, fixed size, no allocation). This is the estimator of DLTdv and dltx, and
/// it equals cv::triangulatePoints' homogeneous solution to second order in the image noise.
/// The residual is the RMS over the cameras used of the distance between the observed pixel
/// and the projection (with lens terms) of the solution. With `max_residual_px` set, while the
/// residual is above it and at least 3 cameras (and more than `min_cameras`) remain, the
/// camera whose removal leaves the smallest residual is dropped and the point re-solved; a
/// point still above the limit is missing. triangulate_tracks runs this on SIMD lanes (4 or
/// 8 points at a time, the widest the CPU has) with exactly the operations of
/// triangulate_point, so a point gets the same bits from either, on any thread split.

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinelab/data/calibration.hpp"
#include "kinelab/data/points3d.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::dlt {

/// The 11 DLT coefficients L1..L11.
using Coefficients = Eigen::Matrix<double, 11, 1>;
/// The lens terms L12..L16 (3 radial, 2 decentering).
using LensTerms = Eigen::Matrix<double, 5, 1>;

// ---------------------------------------------------------------- calibration

/// How calibrate_dlt solves and when it refuses. Defaults are what calibrate.dlt uses.
struct DltOptions {
  int parameters = 11;                   ///< 11 (linear) or 16 (11 + 3 radial + 2 decentering)
  std::string camera;                    ///< camera name, used in error messages
  std::vector<std::string> point_names;  ///< names of the points (column order), for messages; may be empty
  /// Refuse when σ₁/σ₁₁ of the normalised system (or, for 16 parameters, the condition number
  /// of the column-scaled Jacobian at the solution) is above this: the data do not determine
  /// the coefficients.
  double max_condition_number = 1e10;
  /// Refuse as coplanar when the smallest singular value of the centred control points is
  /// below this fraction of the largest (spread off the best-fit plane vs. within it).
  double min_thickness_ratio = 1e-2;
  int max_iterations = 200;  ///< Levenberg–Marquardt iterations (16 parameters)
};

/// The result of calibrating one camera.
struct DltFit {
  CameraCalibration camera;     ///< coefficients, rms_residual_px, condition_number, points_used
  Eigen::VectorXd residual_px;  ///< per control point: distance observed − projected, px
  int iterations = 0;           ///< Levenberg–Marquardt iterations (0 for 11 parameters)
  bool converged = true;        ///< false when the 16-parameter iteration hit max_iterations
};

/// Calibrates one camera from control points `object` (3 × N, any unit; the coefficients
/// are then per that unit) and their image coordinates `image_px` (2 × N). Every column is
/// used; filter out points the view lacks before calling. Throws DataError (naming
/// options.camera, and the points when names are given) for: a non-finite coordinate, fewer
/// than 6 points (8 for 16 parameters), coplanar control points, an ill-conditioned system
/// (the condition number is in the message), or an origin in the camera's focal plane.
KINELAB_TOOLKIT_EXPORT DltFit calibrate_dlt(const Eigen::Matrix3Xd& object, const Eigen::Matrix2Xd& image_px,
                                        const DltOptions& options = {});

/// Throws DataError (naming options.camera when it is set) when the control points `object`
/// (3 × N) are coplanar: the smallest singular value of the centred points is below
/// options.min_thickness_ratio of the largest. calibrate_dlt makes this check on the points
/// of one view; a caller checks the whole set with it to blame the control-point file.
KINELAB_TOOLKIT_EXPORT void check_not_coplanar(const Eigen::Matrix3Xd& object, const DltOptions& options = {});

// ---------------------------------------------------------------- projection

/// The 3x4 projection matrix [L1 L2 L3 L4; L5 L6 L7 L8; L9 L10 L11 1].
KINELAB_TOOLKIT_EXPORT Eigen::Matrix<double, 3, 4> projection_matrix(const Coefficients& dlt);
/// L1..L11 of a 3x4 projection matrix (divided by P(2,3); throws DataError when it is 0).
KINELAB_TOOLKIT_EXPORT Coefficients coefficients_from_projection(const Eigen::Matrix<double, 3, 4>& p);

/// The coefficients for the same camera when every object coordinate is multiplied by
/// `scale` (e.g. 100 for metres → centimetres): L1-3, L5-7, L9-11 divide by it.
KINELAB_TOOLKIT_EXPORT Coefficients rescale_object_units(const Coefficients& dlt, double scale);
/// The coefficients for the same camera in image coordinates u' = au·u + bu, v' = av·v + bv
/// (a change of pixel origin or direction, e.g. av = −1, bv = H for a bottom-left origin).
/// Exact: an affine change of each image axis keeps the DLT form. 11 coefficients only.
KINELAB_TOOLKIT_EXPORT Coefficients convert_image_axes(const Coefficients& dlt, double au, double bu, double av, double bv);

/// The lens model's normalisation and terms, precomputed from one camera (see the file
/// comment). An 11-parameter camera has all terms zero.
struct LensModel {
  double u0_px = 0.0;   ///< principal point, horizontal, px
  double v0_px = 0.0;   ///< principal point, vertical, px
  double du_px = 1.0;   ///< principal distance along u, px
  double dv_px = 1.0;   ///< principal distance along v, px
  double k1 = 0.0;      ///< radial r², L12
  double k2 = 0.0;      ///< radial r⁴, L13
  double k3 = 0.0;      ///< radial r⁶, L14
  double p1 = 0.0;      ///< decentering, L15
  double p2 = 0.0;      ///< decentering, L16
  bool active = false;  ///< true for a 16-parameter camera
};

/// Principal point and principal distances of L1..L11 with `lens` as the terms. Throws
/// DataError when L9 = L10 = L11 = 0 (not a perspective camera).
KINELAB_TOOLKIT_EXPORT LensModel make_lens_model(const Coefficients& dlt, const LensTerms& lens);
/// The lens model of a calibrated camera (lens terms used only when parameters == 16).
KINELAB_TOOLKIT_EXPORT LensModel make_lens_model(const CameraCalibration& camera);

/// Ideal (pinhole) pixel of object point `xyz` (no lens terms). NaN when it projects to
/// infinity (a point in the focal plane).
KINELAB_TOOLKIT_EXPORT Eigen::Vector2d project_ideal(const Coefficients& dlt, const Eigen::Vector3d& xyz);
/// Ideal pixel → observed pixel (applies the lens terms).
KINELAB_TOOLKIT_EXPORT Eigen::Vector2d distort(const LensModel& lens, const Eigen::Vector2d& ideal_px);
/// Observed pixel → ideal pixel: inverts distort() by Newton's method to 1e-12 px (at most
/// 20 iterations). NaN when it does not converge: the point lies outside the range where the
/// lens polynomial is invertible (far beyond the calibrated field). An inactive model returns
/// the point unchanged.
KINELAB_TOOLKIT_EXPORT Eigen::Vector2d undistort(const LensModel& lens, const Eigen::Vector2d& observed_px);
/// Observed pixel of object point `xyz` (with lens terms for a 16-parameter camera).
KINELAB_TOOLKIT_EXPORT Eigen::Vector2d project(const CameraCalibration& camera, const Eigen::Vector3d& xyz);
/// Distance between `observed_px` and the projection of `xyz`, px.
KINELAB_TOOLKIT_EXPORT double reprojection_residual_px(const CameraCalibration& camera, const Eigen::Vector3d& xyz,
                                                   const Eigen::Vector2d& observed_px);

// ---------------------------------------------------------------- triangulation

/// Most cameras one triangulation takes (stack arrays; Points3D::cameras_used is 8-bit).
inline constexpr int kMaxTriangulationCameras = 64;

/// One camera prepared for triangulation (plain data, cheap to copy).
struct TriangulationCamera {
  Coefficients dlt = Coefficients::Zero();  ///< L1..L11
  LensModel lens;                           ///< active for a 16-parameter camera
};

/// Prepares `camera` for triangulate_point / triangulate_tracks.
KINELAB_TOOLKIT_EXPORT TriangulationCamera make_triangulation_camera(const CameraCalibration& camera);

/// Which cameras to use and when to give up.
struct TriangulationOptions {
  int min_cameras = 2;  ///< fewer cameras seeing the point: missing (at least 2)
  /// With ≥ 3 cameras, drop cameras while the RMS residual is above this; a point that stays
  /// above it is missing. Infinity: never drop.
  double max_residual_px = std::numeric_limits<double>::infinity();
};

/// One triangulated point.
struct TriangulationResult {
  Eigen::Vector3d xyz = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< NaN when missing
  double residual_px = std::numeric_limits<double>::quiet_NaN();  ///< RMS reprojection residual, px
  int cameras_used = 0;                                           ///< 0 when missing
  std::uint64_t camera_mask = 0;                                  ///< bit c set when camera c was used
};

/// Triangulates one point. `uv_px` holds 2 values per camera (u, v; NaN = not seen),
/// `weights` one per camera or is empty (all 1). Throws DataError for more than
/// kMaxTriangulationCameras cameras or mismatched spans.
KINELAB_TOOLKIT_EXPORT TriangulationResult triangulate_point(std::span<const TriangulationCamera> cameras,
                                                         std::span<const double> uv_px, std::span<const double> weights,
                                                         const TriangulationOptions& options = {});

/// One camera's image tracks as the batch triangulation reads them: frame f's row starts at
/// `uv_px + f * row_stride`, and landmark l's u is at `u_column[l]` in the row (v follows),
/// or u_column[l] = -1 when this camera has no such landmark.
struct TrackView {
  const double* uv_px = nullptr;       ///< row 0
  Eigen::Index row_stride = 0;         ///< doubles from one frame to the next
  std::vector<Eigen::Index> u_column;  ///< per output landmark
};

/// Triangulates every landmark of every frame into `out`, which must be sized already
/// (out.landmarks set, then out.resize_missing(frames)); u_column.size() == landmarks for
/// every view. Its xyz_m, residual_px and cameras_used are overwritten, every cell of them.
/// `weights` is empty or one per camera. Frames are split across `threads` std::threads (at
/// least 1); no allocation per point. The same bits for a point as triangulate_point, on any
/// thread split and whichever SIMD instruction set the CPU has.
KINELAB_TOOLKIT_EXPORT void triangulate_tracks(std::span<const TriangulationCamera> cameras,
                                           std::span<const TrackView> tracks, std::span<const double> weights,
                                           const TriangulationOptions& options, unsigned threads, Points3D& out);

/// The same triangulation into a new Points3D of `frames` rows and `landmarks` (in the order
/// of every view's u_column): sized without a fill that the triangulation would only
/// overwrite, the fastest way to get a reconstruction. Its fps, t0_s and first_frame are the
/// caller's to set. Throws DataError as the overload above does.
KINELAB_TOOLKIT_EXPORT Points3D triangulate_tracks(std::span<const TriangulationCamera> cameras,
                                               std::span<const TrackView> tracks, std::span<const double> weights,
                                               const TriangulationOptions& options, unsigned threads,
                                               std::vector<std::string> landmarks, Eigen::Index frames);

}  // namespace kinelab::dlt
