// Unwrapping, continuous Euler tracks and interpolation of singular frames.
#include "kinelab/math/angle_series.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "kinelab/error.hpp"

namespace kinelab::math {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

double flag_value(SampleStatus status) {
  switch (status) {
    case SampleStatus::measured: return 0.0;
    case SampleStatus::singular: return 1.0;
    case SampleStatus::missing: return 2.0;
    case SampleStatus::invalid: break;
  }
  return 2.0;
}

double nearest_turn(double angle_rad, double reference_rad) {
  return angle_rad + kTwoPi * std::round((reference_rad - angle_rad) / kTwoPi);
}

void unwrap_angles(Eigen::Ref<Eigen::VectorXd> angles_rad) {
  std::optional<double> previous;
  for (Eigen::Index f = 0; f < angles_rad.size(); ++f) {
    if (!std::isfinite(angles_rad[f])) continue;
    if (previous) angles_rad[f] = nearest_turn(angles_rad[f], *previous);
    previous = angles_rad[f];
  }
}

Eigen::Vector3d continue_euler(EulerSequence sequence, const Eigen::Vector3d& previous_rad,
                               const Eigen::Vector3d& canonical_rad) {
  auto near = [&](const Eigen::Vector3d& q) {
    return Eigen::Vector3d(nearest_turn(q[0], previous_rad[0]), nearest_turn(q[1], previous_rad[1]),
                           nearest_turn(q[2], previous_rad[2]));
  };
  const Eigen::Vector3d first = near(canonical_rad);
  const Eigen::Vector3d second = near(equivalent_euler(sequence, canonical_rad));
  return (second - previous_rad).squaredNorm() < (first - previous_rad).squaredNorm() ? second : first;
}

std::vector<SampleStatus> interpolate_singular(Eigen::Ref<Eigen::MatrixXd> values, std::vector<SampleStatus> status) {
  const Eigen::Index n = values.rows();
  if (static_cast<Eigen::Index>(status.size()) != n)
    throw Error("interpolate_singular: " + std::to_string(status.size()) + " statuses for " + std::to_string(n) +
                " frames");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Index begin = 0;
  while (begin < n) {
    if (status[static_cast<std::size_t>(begin)] == SampleStatus::missing) {
      ++begin;
      continue;
    }
    Eigen::Index end = begin;  // run [begin, end) of non-missing frames
    while (end < n && status[static_cast<std::size_t>(end)] != SampleStatus::missing) ++end;
    std::optional<Eigen::Index> last_measured;
    for (Eigen::Index f = begin; f < end; ++f) {
      if (status[static_cast<std::size_t>(f)] != SampleStatus::singular) {
        last_measured = f;
        continue;
      }
      Eigen::Index next = f + 1;  // next measured frame of the run, if any
      while (next < end && status[static_cast<std::size_t>(next)] == SampleStatus::singular) ++next;
      const bool has_next = next < end;
      if (last_measured && has_next) {
        const double w = static_cast<double>(f - *last_measured) / static_cast<double>(next - *last_measured);
        values.row(f) = (1.0 - w) * values.row(*last_measured) + w * values.row(next);
      } else if (last_measured) {
        values.row(f) = values.row(*last_measured);
      } else if (has_next) {
        values.row(f) = values.row(next);
      } else if (!values.row(f).allFinite()) {
        values.row(f).setConstant(nan);
        status[static_cast<std::size_t>(f)] = SampleStatus::missing;
      }
    }
    begin = end;
  }
  return status;
}

std::string summarize_status(const std::vector<SampleStatus>& status, std::int64_t first_frame) {
  auto ranges = [&](SampleStatus wanted, std::size_t& count) {
    std::string text;
    count = 0;
    std::size_t shown = 0;
    for (std::size_t f = 0; f < status.size();) {
      if (status[f] != wanted) {
        ++f;
        continue;
      }
      std::size_t g = f;
      while (g + 1 < status.size() && status[g + 1] == wanted) ++g;
      count += g - f + 1;
      if (shown++ < 20) {
        text += (text.empty() ? "" : ", ") + std::to_string(static_cast<std::int64_t>(f) + first_frame);
        if (g > f) text += "-" + std::to_string(static_cast<std::int64_t>(g) + first_frame);
      } else if (shown == 21) {
        text += ", ...";
      }
      f = g + 1;
    }
    return text;
  };
  std::size_t singular = 0, missing = 0;
  const std::string singular_frames = ranges(SampleStatus::singular, singular);
  const std::string missing_frames = ranges(SampleStatus::missing, missing);
  if (singular == 0 && missing == 0) return {};
  const std::string of = " of " + std::to_string(status.size()) + " frames";
  std::string line = std::to_string(singular) + of + " interpolated (flag 1)";
  if (singular) line += ": frames " + singular_frames;
  line += "; " + std::to_string(missing) + of + " without a value (NaN, flag 2)";
  if (missing) line += ": frames " + missing_frames;
  return line;
}

Eigen::VectorXd flag_column(const std::vector<SampleStatus>& status) {
  Eigen::VectorXd flags(static_cast<Eigen::Index>(status.size()));
  for (std::size_t f = 0; f < status.size(); ++f) flags[static_cast<Eigen::Index>(f)] = flag_value(status[f]);
  return flags;
}

}  // namespace kinelab::math
