#pragma once
/// \file
/// Reconstructed 3D landmark trajectories.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "kinelab/data/metadata.hpp"
#include "kinelab/data/points2d.hpp"

namespace kinelab {

/// Landmark positions in the lab frame, frames × landmarks × 3, metres.
/// Missing points are NaN in X, Y and Z; their residual is NaN and cameras_used 0.
/// Axes follow the paper (Fig. 3): X–Y is the initial sagittal plane, Y vertical, Z lateral,
/// unless the calibration's control points define another frame.
struct Points3D {
  std::vector<std::string> landmarks;  ///< landmark names, column order
  double fps = 0.0;                    ///< frame rate (frames per second)
  double t0_s = 0.0;                   ///< time of row 0 in seconds
  std::int64_t first_frame = 0;        ///< frame number of row 0 on the common time base
  FrameMatrix xyz_m;                   ///< frames × (3·landmarks): X0 Y0 Z0 X1 ...
  FrameMatrix residual_px;             ///< frames × landmarks: RMS reprojection residual, px (NaN if unknown)
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
      cameras_used;                    ///< frames × landmarks: number of cameras used
  Metadata meta;                       ///< subject, source_file, ...

  /// Number of frames (rows).
  Eigen::Index frames() const { return xyz_m.rows(); }
  /// Number of landmarks.
  Eigen::Index landmark_count() const { return static_cast<Eigen::Index>(landmarks.size()); }
  /// Position of landmark `l` in frame `f`, metres (a view into the storage).
  Eigen::Map<const Eigen::Vector3d> at(Eigen::Index f, Eigen::Index l) const {
    return Eigen::Map<const Eigen::Vector3d>(xyz_m.data() + f * xyz_m.cols() + 3 * l);
  }
  /// Mutable position of landmark `l` in frame `f`, metres.
  Eigen::Map<Eigen::Vector3d> at(Eigen::Index f, Eigen::Index l) {
    return Eigen::Map<Eigen::Vector3d>(xyz_m.data() + f * xyz_m.cols() + 3 * l);
  }
  /// True when landmark `l` has a position in frame `f`.
  bool has(Eigen::Index f, Eigen::Index l) const { return !std::isnan(xyz_m(f, 3 * l)); }
  /// Time of row `f` in seconds.
  double time_s(Eigen::Index f) const { return t0_s + static_cast<double>(f) / fps; }
  /// Column index of a landmark by name.
  std::optional<Eigen::Index> landmark_index(std::string_view name) const {
    for (std::size_t i = 0; i < landmarks.size(); ++i)
      if (landmarks[i] == name) return static_cast<Eigen::Index>(i);
    return std::nullopt;
  }
  /// Allocates `frames` rows for the current landmarks: all missing, residual NaN, 0 cameras.
  void resize_missing(Eigen::Index frames) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    xyz_m.setConstant(frames, 3 * landmark_count(), nan);
    residual_px.setConstant(frames, landmark_count(), nan);
    cameras_used.setZero(frames, landmark_count());
  }
};

}  // namespace kinelab
