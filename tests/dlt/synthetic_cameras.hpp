#pragma once
// Synthetic pinhole cameras and points for the DLT tests: cameras built from intrinsics K,
// a position and a target (P = K [R | t]), so the DLT coefficients that generate the data
// are known exactly, independently of the code under test.
#include <cstdint>
#include <limits>
#include <string>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <kinelab/data/calibration.hpp>
#include <kinelab/math/dlt.hpp>

namespace kinelab::test {

/// A pinhole camera and its exact DLT coefficients.
struct SyntheticCamera {
  Eigen::Matrix3d k;                             ///< intrinsics [f 0 cx; 0 f cy; 0 0 1]
  Eigen::Matrix3d r;                             ///< world → camera rotation (camera z forward, y down)
  Eigen::Vector3d t;                             ///< world → camera translation
  Eigen::Matrix<double, 3, 4> p;                 ///< K [R | t]
  dlt::Coefficients dlt;                         ///< p / p(2,3)
  dlt::LensTerms lens = dlt::LensTerms::Zero();  ///< L12..L16 (k1, k2, k3, p1, p2)

  /// The calibration with these coefficients (11 or, with lens terms, 16 parameters).
  CameraCalibration calibration(const std::string& name, bool with_lens = false) const;
  /// Observed pixel of `x` (lens terms applied when `with_lens`), computed from K, R, t and
  /// the OpenCV-form distortion directly (not through kinelab).
  Eigen::Vector2d observe(const Eigen::Vector3d& x, bool with_lens = false) const;
};

/// A camera at `position` looking at `target` with world Y up in the image's "up" direction.
SyntheticCamera make_camera(const Eigen::Vector3d& position, const Eigen::Vector3d& target, double f_px,
                            double cx_px = 960.0, double cy_px = 540.0);

/// Four cameras around a 2 × 2 × 2 m volume centred at (0, 1, 0), 6-9 m away.
std::vector<SyntheticCamera> four_cameras();

/// `n` points uniformly in the box centre ± half.
Eigen::Matrix3Xd random_points(int n, std::uint32_t seed, const Eigen::Vector3d& centre = {0.0, 1.0, 0.0},
                               const Eigen::Vector3d& half = {1.0, 1.0, 1.0});

/// Projections (2 × n) of `x` in `camera`, plus Gaussian noise of `sigma_px` (0: exact).
Eigen::Matrix2Xd project_all(const SyntheticCamera& camera, const Eigen::Matrix3Xd& x, bool with_lens = false,
                             double sigma_px = 0.0, std::mt19937* rng = nullptr);

/// Largest |a_i − b_i| / scale over each coefficient group with the same unit (L1-3, L4,
/// L5-7, L8, L9-11), scale = the group's norm in `b`: a unit-consistent relative error.
double coefficient_relative_error(const dlt::Coefficients& a, const dlt::Coefficients& b);

/// Calibration options (a function, not designated initializers: -Wextra warns about
/// omitted members).
inline dlt::DltOptions dlt_options(int parameters, std::string camera = {}, std::vector<std::string> names = {}) {
  dlt::DltOptions o;
  o.parameters = parameters;
  o.camera = std::move(camera);
  o.point_names = std::move(names);
  return o;
}

/// Triangulation options.
inline dlt::TriangulationOptions triangulation_options(
    int min_cameras, double max_residual_px = std::numeric_limits<double>::infinity()) {
  dlt::TriangulationOptions o;
  o.min_cameras = min_cameras;
  o.max_residual_px = max_residual_px;
  return o;
}

}  // namespace kinelab::test
