#pragma once
/// \file
/// DLT camera calibrations.

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "kinelab/data/metadata.hpp"

namespace kinelab {

/// One camera's DLT calibration (Abdel-Aziz & Karara 1971).
/// u = (L1 X + L2 Y + L3 Z + L4) / (L9 X + L10 Y + L11 Z + 1),
/// v = (L5 X + L6 Y + L7 Z + L8) / (L9 X + L10 Y + L11 Z + 1), with X, Y, Z in metres and
/// u, v in pixels. The 16-parameter model adds lens terms L12..L16 (3 radial, 2 decentering).
struct CameraCalibration {
  std::string name;                     ///< camera name, matches Points2D::camera
  Eigen::Matrix<double, 11, 1> dlt = Eigen::Matrix<double, 11, 1>::Zero();  ///< L1..L11
  Eigen::Matrix<double, 5, 1> lens = Eigen::Matrix<double, 5, 1>::Zero();   ///< L12..L16, zero for 11
  int parameters = 11;                  ///< 11 or 16
  int image_width_px = 0;               ///< 0 when unknown
  int image_height_px = 0;              ///< 0 when unknown
  double rms_residual_px = std::numeric_limits<double>::quiet_NaN();  ///< over the control points
  double condition_number = std::numeric_limits<double>::quiet_NaN();  ///< of the normalised system
  int points_used = 0;                  ///< control points used for this camera
};

/// Residuals of one control point in the calibration report.
struct ControlPointResidual {
  std::string point;       ///< control point name
  std::string camera;      ///< camera name; empty for the object-space rows
  double residual_px = std::numeric_limits<double>::quiet_NaN();      ///< image residual in that camera
  double error_mm = std::numeric_limits<double>::quiet_NaN();         ///< 3D error from all cameras
  double loo_error_mm = std::numeric_limits<double>::quiet_NaN();     ///< 3D error, leave-one-out
};

/// All cameras of a set-up.
struct CameraSet {
  std::vector<CameraCalibration> cameras;      ///< one per camera
  std::vector<ControlPointResidual> residuals; ///< calibration report, may be empty
  Metadata meta;                               ///< source_file, ...

  /// Camera by name, or nullptr.
  const CameraCalibration* find(std::string_view camera) const {
    for (const auto& c : cameras)
      if (c.name == camera) return &c;
    return nullptr;
  }
};

}  // namespace kinelab
