#pragma once
/// \file
/// One camera's landmark image coordinates.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "kinelab/data/metadata.hpp"

namespace kinelab {

/// Row-major frames × columns matrix: one frame's values are contiguous.
using FrameMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Image coordinates of landmarks seen by one camera, frames × landmarks, in pixels.
/// Missing ("not digitized") points are NaN in both u and v.
/// Pixel convention: origin at the top-left of the image, u to the right, v downwards,
/// unless the source said otherwise and the input plugin converted it.
struct Points2D {
  std::string camera;                  ///< camera name, matches CameraCalibration::name
  std::vector<std::string> landmarks;  ///< landmark names, column order
  double fps = 0.0;                    ///< frame rate (frames per second)
  double t0_s = 0.0;                   ///< time of row 0 in seconds
  std::int64_t first_frame = 0;        ///< frame number of row 0 in the source
  int image_width_px = 0;              ///< 0 when unknown
  int image_height_px = 0;             ///< 0 when unknown
  FrameMatrix uv_px;                   ///< frames × (2·landmarks): u0 v0 u1 v1 ...
  Metadata meta;                       ///< subject, source_file, ...

  /// Number of frames (rows).
  Eigen::Index frames() const { return uv_px.rows(); }
  /// Number of landmarks.
  Eigen::Index landmark_count() const { return static_cast<Eigen::Index>(landmarks.size()); }
  /// Horizontal coordinate of landmark `l` in frame `f`, px.
  double u(Eigen::Index f, Eigen::Index l) const { return uv_px(f, 2 * l); }
  /// Vertical coordinate of landmark `l` in frame `f`, px.
  double v(Eigen::Index f, Eigen::Index l) const { return uv_px(f, 2 * l + 1); }
  /// True when landmark `l` was digitized in frame `f`.
  bool has(Eigen::Index f, Eigen::Index l) const { return !std::isnan(u(f, l)) && !std::isnan(v(f, l)); }
  /// Time of row `f` in seconds.
  double time_s(Eigen::Index f) const { return t0_s + static_cast<double>(f) / fps; }
  /// Column index of a landmark by name.
  std::optional<Eigen::Index> landmark_index(std::string_view name) const {
    for (std::size_t i = 0; i < landmarks.size(); ++i)
      if (landmarks[i] == name) return static_cast<Eigen::Index>(i);
    return std::nullopt;
  }
  /// Allocates `frames` rows for the current landmarks, all missing.
  void resize_missing(Eigen::Index frames) {
    uv_px.setConstant(frames, 2 * landmark_count(), std::numeric_limits<double>::quiet_NaN());
  }
};

}  // namespace kinelab
