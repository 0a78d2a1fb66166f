#include "segment_euler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <kinelab/math/angular_velocity.hpp>
#include <kinelab/math/central_difference.hpp>
#include <kinelab/math/segment_frame.hpp>

namespace kinelab_euler {

namespace km = kinelab::math;

SegmentEulerResult segment_euler(const kinelab::Points3D& points, const SegmentColumns& columns,
                                 const SegmentEulerOptions& options) {
  const Eigen::Index n = points.frames();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SegmentEulerResult out;
  out.angles_rad = Eigen::MatrixXd::Constant(n, 3, nan);
  out.origin_m = Eigen::MatrixXd::Constant(n, 3, nan);
  out.status.assign(static_cast<std::size_t>(n), km::SampleStatus::missing);

  // 1. Frames and canonical angles, frame by frame.
  std::vector<Eigen::Matrix3d> rotation(static_cast<std::size_t>(n), Eigen::Matrix3d::Constant(nan));
  Eigen::MatrixXd canonical = Eigen::MatrixXd::Constant(n, 3, nan);
  std::vector<bool> frame_defined(static_cast<std::size_t>(n), false);
  for (Eigen::Index f = 0; f < n; ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    if (!points.has(f, columns.proximal) || !points.has(f, columns.distal)) continue;
    out.origin_m.row(f) = (points.at(f, columns.proximal) +
                           options.mass_centre_ratio * (points.at(f, columns.distal) - points.at(f, columns.proximal)))
                              .transpose();
    if (!points.has(f, columns.adjacent_proximal) || !points.has(f, columns.adjacent_distal)) continue;
    ++out.present_frames;
    const km::SegmentFrameResult frame = km::paper_segment_frame(
        points.at(f, columns.proximal), points.at(f, columns.distal), points.at(f, columns.adjacent_proximal),
        points.at(f, columns.adjacent_distal), options.mass_centre_ratio, options.singular_threshold_rad);
    if (frame.status != km::FrameStatus::ok) {
      ++out.undefined_frames;
      out.status[fi] = km::SampleStatus::singular;
      continue;
    }
    frame_defined[fi] = true;
    rotation[fi] = frame.frame.axes;
    // The gimbal threshold never goes below the numerical one (exact locks show as ~1e-16).
    const km::EulerAngles e =
        km::matrix_to_euler(options.sequence, frame.frame.axes,
                            std::max(options.singular_threshold_rad, km::kDefaultGimbalThresholdRad));
    canonical.row(f) = e.angles_rad.transpose();
    if (e.gimbal_lock) {
      ++out.locked_frames;
      out.status[fi] = km::SampleStatus::singular;
    } else {
      out.status[fi] = km::SampleStatus::measured;
    }
  }

  // 2. A continuous track through the measured frames (branch and 2π chosen next to the
  //    previous measured frame); locked frames keep their own (exact but not unique) angles
  //    continued the same way, for runs that have no measured frame to interpolate from.
  Eigen::MatrixXd track = Eigen::MatrixXd::Constant(n, 3, nan);
  std::optional<Eigen::Vector3d> previous;
  for (Eigen::Index f = 0; f < n; ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    if (!frame_defined[fi]) continue;
    const Eigen::Vector3d q = canonical.row(f).transpose();
    const Eigen::Vector3d c = previous ? km::continue_euler(options.sequence, *previous, q) : q;
    track.row(f) = c.transpose();
    if (out.status[fi] == km::SampleStatus::measured) previous = c;
  }

  // 3. Interpolate the singular frames from their measured neighbours (the paper's rule).
  out.status = km::interpolate_singular(track, out.status);

  // 4. Reported angles: the track, or the canonical range.
  for (Eigen::Index f = 0; f < n; ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    if (out.status[fi] == km::SampleStatus::missing) continue;
    if (options.unwrap) {
      out.angles_rad.row(f) = track.row(f);
    } else if (out.status[fi] == km::SampleStatus::measured) {
      out.angles_rad.row(f) = canonical.row(f);
    } else {
      out.angles_rad.row(f) = km::canonical_euler(options.sequence, track.row(f).transpose()).transpose();
    }
  }

  // 5. Angular velocity from the angle derivatives (eq. 18), always on the continuous track.
  const double step_s = 1.0 / points.fps;
  Eigen::MatrixXd rates(n, 3);
  for (int k = 0; k < 3; ++k) rates.col(k) = km::central_difference(track.col(k), step_s);
  out.omega_euler_rad_s = Eigen::MatrixXd::Constant(n, 3, nan);
  for (Eigen::Index f = 0; f < n; ++f) {
    if (!rates.row(f).allFinite()) continue;
    out.omega_euler_rad_s.row(f) =
        km::angular_velocity_from_euler_rates(options.sequence, track.row(f).transpose(), rates.row(f).transpose())
            .transpose();
  }

  // 6. Angular velocity from the rotation matrices (ω̂ = Rᵀ Ṙ). Frames whose segment frame
  //    was undefined but interpolated use the rotation of their interpolated angles.
  for (Eigen::Index f = 0; f < n; ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    if (!frame_defined[fi] && out.status[fi] == km::SampleStatus::singular)
      rotation[fi] = km::euler_to_matrix(options.sequence, track.row(f).transpose());
  }
  const auto omega = km::angular_velocity_series(rotation, step_s);
  out.omega_matrix_rad_s = Eigen::MatrixXd::Constant(n, 3, nan);
  for (Eigen::Index f = 0; f < n; ++f) out.omega_matrix_rad_s.row(f) = omega[static_cast<std::size_t>(f)].transpose();
  return out;
}

}  // namespace kinelab_euler
