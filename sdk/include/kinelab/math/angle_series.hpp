#pragma once
/// \file
/// Angle time series: unwrapping, continuous Euler-angle tracks and interpolation of the
/// frames where an angle is undefined or not unique (paper section 4: "前後の値からその値を
/// 補間する" — such values are interpolated from the neighbouring ones).
///
/// Unwrapping (the paper: where an angle becomes discontinuous during 2–3 turns, add to the
/// previous value so it stays continuous): an angle jumping by more than π between two
/// consecutive valid samples is shifted by the multiple of 2π that brings it nearest the
/// previous valid sample (numpy.unwrap's rule, skipping missing samples).
///
/// Euler tracks: every rotation has two angle triples (euler.hpp), and a motion that
/// passes near the middle angle's singular value switches between them in the canonical
/// range (β bounces off 0 while α and γ jump by π). continue_euler picks, of the two
/// triples each moved by 2π multiples next to the previous frame's angles, the one nearest
/// in the sum of squared differences, so all three angles stay continuous.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinelab/math/euler.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// What a sample of an angle series is. Zero is "invalid".
enum class SampleStatus {
  invalid = 0,
  measured,  ///< computed from the data of that frame
  singular,  ///< undefined or not unique in that frame: interpolated from neighbours
  missing,   ///< no value (NaN): data missing, or singular with no valid neighbour
};

/// The value written to `<name>_flag` series: 0 measured, 1 singular (interpolated), 2 missing.
KINELAB_TOOLKIT_EXPORT double flag_value(SampleStatus status);

/// `angle_rad` moved by the multiple of 2π that brings it nearest `reference_rad`.
KINELAB_TOOLKIT_EXPORT double nearest_turn(double angle_rad, double reference_rad);

/// Unwraps `angles_rad` in place (see the file comment); NaN samples are skipped and stay NaN.
KINELAB_TOOLKIT_EXPORT void unwrap_angles(Eigen::Ref<Eigen::VectorXd> angles_rad);

/// Of the two solutions of `canonical_rad` (euler.hpp), each moved by 2π multiples next to
/// `previous_rad`, the one nearest `previous_rad` (see the file comment).
KINELAB_TOOLKIT_EXPORT Eigen::Vector3d continue_euler(EulerSequence sequence, const Eigen::Vector3d& previous_rad,
                                                  const Eigen::Vector3d& canonical_rad);

/// Fills the `singular` samples of `values` (frames × columns) in place. Each maximal run of
/// frames that are not `missing` is treated on its own (never across missing data): a
/// singular frame gets the linear interpolation between the nearest measured frames of its
/// run, or the nearest measured frame's value at a run end. In a run without any measured
/// frame, singular frames keep their values when all finite (the caller's best value) and
/// become `missing` (NaN) otherwise. Returns the statuses after filling.
/// Throws kinelab::Error when `status` and `values` have different numbers of frames.
KINELAB_TOOLKIT_EXPORT std::vector<SampleStatus> interpolate_singular(Eigen::Ref<Eigen::MatrixXd> values,
                                                                  std::vector<SampleStatus> status);

/// One line for the log: how many frames are singular (interpolated, flag 1) and missing
/// (NaN, flag 2), with their frame numbers (row + first_frame) as ranges, e.g.
/// "3 of 120 frames interpolated (flag 1): 17-19; 0 missing". Empty when all are measured.
KINELAB_TOOLKIT_EXPORT std::string summarize_status(const std::vector<SampleStatus>& status, std::int64_t first_frame);

/// The `<name>_flag` column for `status` (flag_value of each frame).
KINELAB_TOOLKIT_EXPORT Eigen::VectorXd flag_column(const std::vector<SampleStatus>& status);

/// Description used for every `<name>_flag` series.
inline constexpr const char* kFlagDescription =
    "0 measured, 1 interpolated from neighbouring frames (undefined or not unique there), 2 no value (NaN)";

}  // namespace kinelab::math
