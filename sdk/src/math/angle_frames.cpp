// The frame loop of scalar angle metrics (relative, projected, plane angles).
#include "kinelab/math/angle_frames.hpp"

#include <limits>

#include "kinelab/error.hpp"
#include "kinelab/math/series_columns.hpp"
#include "kinelab/math/units.hpp"

namespace kinelab::math {

void append_flag_series(SeriesSet& set, const std::string& name, const std::vector<SampleStatus>& status) {
  append_series(set, {name + "_flag", "1", kFlagDescription}, flag_column(status));
}

void append_angle_series(SeriesSet& set, SeriesInfo info, const AngleMessages& messages, Logger& log,
                         const std::function<FrameAngle(Eigen::Index frame)>& angle_of) {
  const Eigen::Index n = set.frames();
  Eigen::VectorXd angle_deg = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<SampleStatus> status(static_cast<std::size_t>(n), SampleStatus::missing);
  Eigen::Index present = 0, undefined = 0;
  for (Eigen::Index f = 0; f < n; ++f) {
    const FrameAngle angle = angle_of(f);
    if (!angle.has_data()) continue;
    ++present;
    if (!angle.angle_rad()) {
      ++undefined;
      continue;
    }
    angle_deg[f] = *angle.angle_rad() * kRadToDeg;
    status[static_cast<std::size_t>(f)] = SampleStatus::measured;
  }
  if (present == 0) throw DataError(messages.what + ": " + messages.no_data);
  if (undefined == present) throw DataError(messages.what + ": " + messages.all_undefined);
  const std::string summary = summarize_status(status, set.first_frame);
  if (!summary.empty())
    log.warn(messages.what + ": " + summary +
             (undefined && !messages.undefined_note.empty()
                  ? " (" + std::to_string(undefined) + " of them undefined: " + messages.undefined_note + ")"
                  : std::string()));
  log.info(messages.what + messages.info);
  const std::string name = info.name;
  append_series(set, std::move(info), angle_deg);
  append_flag_series(set, name, status);
}

DataDescription angle_series_description(const std::string& name) {
  return DataDescription::series_set({{name, "deg", ""}, {name + "_flag", "1", ""}});
}

}  // namespace kinelab::math
