#pragma once
/// \file
/// Runs of consecutive finite samples: missing samples (NaN) split a signal, and the
/// conditioning code (filtering, differentiation) treats every run on its own.

#include <vector>

#include <Eigen/Core>

#include "kinelab/math/central_difference.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// Samples [begin, begin + length) of a signal, all finite.
struct SampleRun {
  Eigen::Index begin = 0;   ///< index of the first sample of the run
  Eigen::Index length = 0;  ///< number of samples (>= 1)
};

/// The maximal runs of finite samples of `x`, in order. Samples that are NaN or ±inf
/// belong to no run.
KINELAB_TOOLKIT_EXPORT std::vector<SampleRun> finite_runs(const ConstSampleView& x);

}  // namespace kinelab::math
