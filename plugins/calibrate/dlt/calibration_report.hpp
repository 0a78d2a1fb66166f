#pragma once
// calibrate.dlt's work: calibrate each camera from the control points it shows, then the
// report — image residual per camera and point, object-space error of each control point
// reconstructed from all cameras, and its leave-one-out error.
#include <iosfwd>
#include <string>
#include <vector>

#include <kinelab/data/calibration.hpp>

#include "calibration_points_csv.hpp"

namespace kinelab_calibrate_dlt {

/// One camera's image points.
struct CameraInput {
  std::string name;   ///< camera name (the key of `image_points`)
  ImagePoints image;  ///< aligned with the control points
};

/// Everything calibrate.dlt produces.
struct CalibrationOutcome {
  kinelab::CameraSet set;          ///< cameras and report rows
  std::vector<std::string> notes;  ///< warnings for the log (points not reconstructed, ...)
};

/// Calibrates every camera with `parameters` (11 or 16) and builds the report. Throws
/// kinelab::DataError (prefixed with the image-point file) when a camera cannot be calibrated.
CalibrationOutcome calibrate_and_report(const ControlPoints& control, const std::vector<CameraInput>& cameras,
                                        int parameters);

/// Writes the report rows as CSV: point,camera,residual_px,error_mm,loo_error_mm. A row with
/// a camera holds that camera's image residual; the row with an empty camera holds the
/// point's object-space errors.
void write_residuals_csv(std::ostream& out, const kinelab::CameraSet& set);

}  // namespace kinelab_calibrate_dlt
