#pragma once
/// \file
/// The frame loop every scalar angle metric repeats: compute the angle in each frame, count
/// the frames that have the data and those where the angle is undefined, refuse a series
/// without any value, log the counts, and append the angle (degrees) and its `<name>_flag`
/// series. A plugin gives only the per-frame angle:
///
///     km::append_angle_series(*out, {name, "deg", "angle between a and b"}, messages, ctx.log(),
///                             [&](Eigen::Index f) -> km::FrameAngle {
///                               const Eigen::Vector3d a = ..., b = ...;
///                               if (!a.allFinite() || !b.allFinite()) return km::FrameAngle::no_data();
///                               return km::relative_angle_rad(a, b);  // std::nullopt: undefined
///                             });

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinelab/data/series.hpp"
#include "kinelab/description.hpp"
#include "kinelab/math/angle_series.hpp"
#include "kinelab/plugin.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// One frame's angle as a metric computes it: a value in radians, undefined (the data is
/// there but the angle is not: a zero vector, parallel vectors), or no data (a landmark
/// missing). Undefined and no-data frames both get NaN and flag 2; only the first count as
/// frames with data.
struct FrameAngle {
  /// The value `angle_rad`, or undefined when it is std::nullopt (as vector_angles.hpp gives them).
  FrameAngle(std::optional<double> angle_rad) : value_rad(angle_rad) {}  // NOLINT: implicit
  /// A frame without the data the angle needs.
  static FrameAngle no_data() {
    FrameAngle f(std::nullopt);
    f.data_present = false;
    return f;
  }
  /// A frame with data but no angle.
  static FrameAngle undefined() { return FrameAngle(std::nullopt); }
  /// True unless no_data().
  bool has_data() const { return data_present; }
  /// The angle, when defined.
  const std::optional<double>& angle_rad() const { return value_rad; }

  std::optional<double> value_rad;  ///< the angle in radians; nullopt when undefined or no data
  bool data_present = true;         ///< false for a frame without the data the angle needs
};

/// The texts of an angle metric's messages (see append_angle_series).
struct AngleMessages {
  std::string what;            ///< subject of every message, e.g. "relative angle 'knee'"
  std::string no_data;         ///< DataError "<what>: <no_data>" when no frame has the data
  std::string all_undefined;   ///< DataError "<what>: <all_undefined>" when every frame with data is undefined
  std::string undefined_note;  ///< added to the warning as " (<n> of them undefined: <note>)" when n > 0;
                               ///< empty: nothing added
  std::string info;            ///< logged (info) after the counts as "<what><info>"
};

/// Appends `<name>_flag` (flag_column of `status`, described by kFlagDescription) to `set`.
KINELAB_TOOLKIT_EXPORT void append_flag_series(SeriesSet& set, const std::string& name,
                                           const std::vector<SampleStatus>& status);

/// Runs `angle_of(f)` for every row f of `set` (a set on the time base of the points, see
/// series_columns.hpp) and appends `info` (the angle in degrees, NaN where there is none)
/// and `<info.name>_flag` (0 measured, 2 no value). Throws DataError when no frame has the
/// data or every frame with data is undefined; otherwise logs a warning with
/// summarize_status when some frame has no value, then the info line.
KINELAB_TOOLKIT_EXPORT void append_angle_series(SeriesSet& set, SeriesInfo info, const AngleMessages& messages,
                                            Logger& log, const std::function<FrameAngle(Eigen::Index frame)>& angle_of);

/// For Stage::describe(): the series append_angle_series gives, `name` in degrees and its
/// `name_flag` (unit "1").
KINELAB_TOOLKIT_EXPORT DataDescription angle_series_description(const std::string& name);

}  // namespace kinelab::math
