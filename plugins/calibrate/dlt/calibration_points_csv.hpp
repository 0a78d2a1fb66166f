#pragma once
// Reading calibrate.dlt's inputs: the control points (CSV name,X,Y,Z) and one camera's
// image points (CSV name,u,v).
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace kinelab_calibrate_dlt {

/// The control points, in metres.
struct ControlPoints {
  std::string source;              ///< file name for messages
  std::string last_row;            ///< "file:line" of the last row (for the cut-line warning)
  std::vector<std::string> names;  ///< point names, file order
  Eigen::Matrix3Xd xyz_m;          ///< 3 × points, metres
};

/// Reads `file` (header with columns name, X, Y, Z in any order; x, y, z accepted), every
/// row one point with a unique name and all three coordinates, converted to metres:
/// divided by `units_per_metre` (100 for cm: division by an exact integer rounds once).
/// Throws kinelab::DataError with file:line.
ControlPoints read_control_points(const std::filesystem::path& file, double units_per_metre);

/// One camera's image points, aligned with the control points.
struct ImagePoints {
  std::string source;      ///< file name for messages
  std::string last_row;    ///< "file:line" of the last row; empty for a header only
  Eigen::Matrix2Xd uv_px;  ///< 2 × control points; NaN where this view lacks the point
  int digitised = 0;       ///< columns that are not NaN
};

/// Reads `file` (header with columns name, u, v): names must be control points, each at most
/// once; an empty or NaN u and v (or an absent row) means the view does not show the point.
/// A row with only one of u, v is an error.
ImagePoints read_image_points(const std::filesystem::path& file, const ControlPoints& control);

}  // namespace kinelab_calibrate_dlt
