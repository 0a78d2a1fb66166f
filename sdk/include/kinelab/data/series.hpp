#pragma once
/// \file
/// Named time series (angles, angular velocities, ...) and events.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "kinelab/data/metadata.hpp"

namespace kinelab {

/// Name, unit and meaning of one series.
struct SeriesInfo {
  std::string name;         ///< e.g. "knee_angle", "thigh_theta"
  std::string unit;         ///< e.g. "deg", "deg/s", "1" for flags
  std::string description;  ///< one line
};

/// Time series on one time base: frames × series, column-major so each series is contiguous.
/// Missing samples are NaN.
struct SeriesSet {
  double fps = 0.0;               ///< samples per second
  double t0_s = 0.0;              ///< time of row 0
  std::int64_t first_frame = 0;   ///< frame number of row 0
  std::vector<SeriesInfo> series; ///< column descriptions
  Eigen::MatrixXd values;         ///< frames × series
  Metadata meta;                  ///< subject, source_file, ...

  /// Number of samples.
  Eigen::Index frames() const { return values.rows(); }
  /// Time of row `f` in seconds.
  double time_s(Eigen::Index f) const { return t0_s + static_cast<double>(f) / fps; }
  /// Column index of a series by name.
  std::optional<Eigen::Index> index(std::string_view name) const {
    for (std::size_t i = 0; i < series.size(); ++i)
      if (series[i].name == name) return static_cast<Eigen::Index>(i);
    return std::nullopt;
  }
};

/// A named instant, e.g. "takeoff" or "touchdown".
struct Event {
  std::string name;    ///< event name
  double time_s = 0.0; ///< time on the common time base
  std::string detail;  ///< how it was found, e.g. "right_toe height < 0.03 m"
};

/// Events of one capture, in time order.
struct EventList {
  std::vector<Event> events;  ///< events
  Metadata meta;              ///< subject, source_file, ...
};

}  // namespace kinelab
