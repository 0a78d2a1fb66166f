#pragma once
/// \file
/// Analog channels (force plates, EMG, ...) sampled at their own rate, and the force plates
/// that some of them belong to (as in a C3D file's ANALOG and FORCE_PLATFORM groups).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "kinelab/data/metadata.hpp"

namespace kinelab {

/// Name, unit and meaning of one analog channel.
struct AnalogChannel {
  std::string name;         ///< e.g. "Fz1", "EMG_rectus_femoris"
  std::string unit;         ///< e.g. "N", "N.m", "V"
  std::string description;  ///< one line
};

/// A force plate whose signals are analog channels of the same AnalogSet.
struct ForcePlate {
  /// C3D FORCE_PLATFORM:TYPE: 1 (Fx Fy Fz Px Py Tz), 2 (Fx Fy Fz Mx My Mz), 3 (8 channels,
  /// Kistler), 4 (as 2 with a calibration matrix); 0 when unknown.
  int type = 0;
  /// The plate's four corners in the lab frame, metres, in the C3D order (corner 1 is in
  /// the +x +y quadrant of the plate's own frame, then around).
  std::array<Eigen::Vector3d, 4> corners_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  /// The sensor's origin relative to the plate's surface centre, in the plate's frame,
  /// metres (C3D FORCE_PLATFORM:ORIGIN).
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  /// Column indices in AnalogSet::values of the plate's force/moment channels, in the
  /// order of its type (type 2: Fx Fy Fz Mx My Mz).
  std::vector<Eigen::Index> channels;
};

/// Analog channels on one time base: samples × channels, column-major so each channel is
/// contiguous. Missing samples are NaN.
struct AnalogSet {
  double rate_hz = 0.0;                   ///< samples per second (often a multiple of the camera fps)
  double t0_s = 0.0;                      ///< time of sample 0, seconds, on the capture's time base
  std::int64_t first_sample = 0;          ///< sample number of row 0 in the source
  std::vector<AnalogChannel> channels;    ///< column descriptions
  Eigen::MatrixXd values;                 ///< samples × channels, in the channels' units
  std::vector<ForcePlate> force_plates;   ///< plates among the channels, may be empty
  Metadata meta;                          ///< subject, source_file, ...

  /// Number of samples (rows).
  Eigen::Index samples() const { return values.rows(); }
  /// Number of channels (columns).
  Eigen::Index channel_count() const { return static_cast<Eigen::Index>(channels.size()); }
  /// Time of row `i` in seconds.
  double time_s(Eigen::Index i) const { return t0_s + static_cast<double>(i) / rate_hz; }
  /// Column index of a channel by name.
  std::optional<Eigen::Index> index(std::string_view name) const {
    for (std::size_t i = 0; i < channels.size(); ++i)
      if (channels[i].name == name) return static_cast<Eigen::Index>(i);
    return std::nullopt;
  }
};

}  // namespace kinelab
