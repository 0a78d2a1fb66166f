#pragma once
// Pieces of calibrate_dlt shared by the linear (dlt_calibration.cpp) and the lens
// (dlt_lens_calibration.cpp) solvers. Private to the SDK library.
#include <string>

#include <Eigen/Core>

#include "kinelab/math/dlt.hpp"

namespace kinelab::dlt::detail {

/// Hartley similarity transforms: normalised = T · (point, 1).
struct HartleyFrames {
  Eigen::Matrix4d object = Eigen::Matrix4d::Identity();  ///< centroid → 0, mean distance → √3
  Eigen::Matrix3d image = Eigen::Matrix3d::Identity();   ///< centroid → 0, mean distance → √2
};

/// The transforms for these points (Hartley & Zisserman alg. 4.2).
HartleyFrames hartley_frames(const Eigen::Matrix3Xd& object, const Eigen::Matrix2Xd& image_px);

/// "camera 'left': " (or "" when unnamed), the prefix of every message.
std::string camera_prefix(const DltOptions& options);

/// 16-parameter refinement: starts from the linear projection matrix `p` and returns the
/// fit (coefficients, lens terms, condition number of the column-scaled Jacobian, iterations).
/// Throws DataError when the result is ill-conditioned.
DltFit refine_lens_terms(const Eigen::Matrix3Xd& object, const Eigen::Matrix2Xd& image_px, const HartleyFrames& frames,
                         const Eigen::Matrix<double, 3, 4>& p, const DltOptions& options);

}  // namespace kinelab::dlt::detail
