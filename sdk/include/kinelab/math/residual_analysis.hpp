#pragma once
/// \file
/// Winter's residual analysis: choosing a low-pass cutoff from the data (Winter 2009,
/// "Biomechanics and Motor Control of Human Movement", 4th ed., ch. 3, residual analysis).
///
/// Method, for one landmark (its X, Y, Z channels together) or any set of channels:
/// 1. For the cutoffs f_k = k · f_N / steps, k = 1 .. steps − 1 (f_N = fs / 2 the Nyquist
///    frequency), filter every channel with the zero-lag Butterworth of butterworth.hpp
///    (same order, padding and gap handling as the stage uses) and compute the residual
///    R(f_k) = sqrt( Σ (x − x̂)² / N ) over all finite samples of all channels.
/// 2. Above the signal's bandwidth the residual is that of (nearly white) noise and falls
///    about linearly with the cutoff. Fit a straight line R ≈ a + s·f by least squares to
///    the noise tail: the grid cutoffs in [tail_from · f_N, tail_to · f_N] (defaults 0.3 and
///    0.7; above ~0.7 f_N the bilinear transform bends the curve down towards 0).
/// 3. The intercept a estimates the RMS of the noise. The chosen cutoff is where the
///    residual curve first falls to a, scanning upwards from the lowest cutoff, linearly
///    interpolated between the two grid cutoffs that bracket the crossing: the cutoff that
///    lets through as much noise as signal distortion it causes (Winter's trade-off).
/// The analysis fails (no cutoff) when the signal does not vary (residual at the lowest
/// cutoff below 1e-10 of its largest magnitude), when the residual is already at or below a
/// at the lowest grid cutoff, when it never reaches a, or when no run has more samples than
/// the pad.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// Settings of the residual analysis.
struct ResidualAnalysisOptions {
  int total_order = 4;      ///< order of the zero-lag Butterworth used (even, >= 2)
  int steps = 100;          ///< the grid is f_k = k f_N / steps, k = 1 .. steps − 1
  double tail_from = 0.3;   ///< start of the noise tail, fraction of the Nyquist frequency
  double tail_to = 0.7;     ///< end of the noise tail, fraction of the Nyquist frequency
};

/// The residual curve and the cutoff chosen from it.
struct ResidualAnalysis {
  std::vector<double> cutoff_hz;      ///< grid of cutoffs tried
  std::vector<double> residual;       ///< R(f) at each grid cutoff, in the signal's unit
  double tail_from_hz = 0.0;          ///< noise tail fitted from ...
  double tail_to_hz = 0.0;            ///< ... to, Hz
  double noise_rms = 0.0;             ///< intercept a of the tail line, in the signal's unit
  double noise_slope_per_hz = 0.0;    ///< slope s of the tail line, signal unit per Hz
  std::optional<double> chosen_cutoff_hz;  ///< where R(f) = a; empty when the analysis failed
  std::string failure;                ///< why no cutoff was chosen, empty on success
};

/// Runs the residual analysis over `channels` (each sampled at `sample_rate_hz`; NaN samples
/// are missing and split the channel into runs filtered separately). Throws kinelab::Error
/// for invalid options (order, steps < 10, tail fractions not 0 < from < to < 1, fewer than
/// 3 grid cutoffs in the tail) or a non-positive sample rate.
KINELAB_TOOLKIT_EXPORT ResidualAnalysis residual_analysis(const std::vector<Eigen::VectorXd>& channels,
                                                      double sample_rate_hz,
                                                      const ResidualAnalysisOptions& options = {});

}  // namespace kinelab::math
