#pragma once
/// \file
/// Derivatives of uniformly sampled signals by finite differences.
///
/// Method (step h = 1 / fps, the sample interval, in seconds):
/// - First derivative, interior samples: the central difference
///   x'(i) = (x(i+1) − x(i−1)) / (2h), error −h²/6 · x'''.
/// - First derivative at the two ends of a run: the second-order one-sided differences
///   x'(0) = (−3 x(0) + 4 x(1) − x(2)) / (2h) and
///   x'(n−1) = (3 x(n−1) − 4 x(n−2) + x(n−3)) / (2h), error h²/3 · x'''.
///   All three formulas are exact for quadratics. A run of exactly 2 samples gets the
///   first-order difference (x(1) − x(0)) / h at both samples; a run of 1 sample has no
///   derivative (NaN).
/// - Second derivative, interior: x''(i) = (x(i+1) − 2 x(i) + x(i−1)) / h², error −h²/12 · x''''.
///   Ends of a run of 4 or more samples: x''(0) = (2 x(0) − 5 x(1) + 4 x(2) − x(3)) / h²
///   (and mirrored at the end), error 11h²/12 · x''''; exact for cubics. A run of exactly 3
///   samples gets the central value at all three; runs of 1 or 2 samples give NaN.
///
/// Each error term is evaluated at some point ξ inside the stencil (the Peano kernels keep one
/// sign), so |error| <= coefficient · h² · max|x'''| (or max|x''''|) holds strictly.
///
/// Missing samples (NaN) split the signal into runs of consecutive finite samples; every
/// run is differentiated on its own, never across a gap, and missing samples stay NaN.
/// Differentiate the conditioned (filtered) signal: differences amplify noise by ~1/h.

#include <Eigen/Core>

#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// A read-only view of a column of samples, contiguous or strided (e.g. one coordinate
/// column of a row-major FrameMatrix: `points.xyz_m.col(3 * l + 1)`).
using ConstSampleView = Eigen::Ref<const Eigen::VectorXd, 0, Eigen::InnerStride<>>;

/// First derivative of `x` sampled every `step_s` seconds (see the file comment for the
/// formulas). Same length as `x`; NaN where `x` is NaN or the run is a single sample.
/// Throws kinelab::Error when `step_s` is not a positive finite number.
KINELAB_TOOLKIT_EXPORT Eigen::VectorXd central_difference(const ConstSampleView& x, double step_s);

/// Second derivative of `x` sampled every `step_s` seconds (see the file comment). Same
/// length as `x`; NaN where `x` is NaN or the run has fewer than 3 samples.
/// Throws kinelab::Error when `step_s` is not a positive finite number.
KINELAB_TOOLKIT_EXPORT Eigen::VectorXd central_second_difference(const ConstSampleView& x, double step_s);

}  // namespace kinelab::math
