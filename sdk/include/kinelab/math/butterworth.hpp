#pragma once
/// \file
/// Digital low-pass Butterworth filters and their zero-lag (forward–backward) application.
///
/// Design. A single pass of order m is the analog Butterworth prototype mapped by the
/// bilinear transform with pre-warping, so that its digital response is exactly
///   |H_pass(f)|² = 1 / (1 + (tan(π f / fs) / tan(π f_p / fs))^(2m)),
/// i.e. −3 dB (|H_pass|² = 1/2) at the pass cutoff f_p. It is kept as second-order sections
/// (biquads; one first-order section when m is odd), the same filter as
/// scipy.signal.butter(m, f_p / (fs / 2)).
///
/// Zero-lag filter. Running the same pass forwards and then backwards (n = 2 passes) cancels
/// the phase and squares the magnitude: |H_zl(f)| = |H_pass(f)|². Its total order is 2m
/// (`total_order`, default 4 → m = 2). For the zero-lag filter to be −3 dB at the requested
/// cutoff f_c, i.e. |H_zl(f_c)|² = 1/2, each pass must be designed with a higher cutoff
/// (Winter 2009, "Biomechanics and Motor Control of Human Movement", ch. 3). From |H_pass(f_c)|^(2n) = 1/2:
///   (1 + r^(2m))^n = 2  ⇒  r = tan(π f_c / fs) / tan(π f_p / fs) = C,
///   C = (2^(1/n) − 1)^(1/(2m))            (C = 0.8022 for n = 2, m = 2),
/// so the pass is designed with tan(π f_p / fs) = tan(π f_c / fs) / C. The correction is
/// applied to the pre-warped frequency, which makes the −3 dB point exact, not approximate.
///
/// End effects. Each run of samples is extended at both ends by odd reflection about its end
/// sample, exactly as scipy.signal.filtfilt(b, a, x, padtype='odd') does:
///   left:  2 x(0) − x(i),  right: 2 x(L−1) − x(L−1−i),  i = 1 .. pad,
/// with pad = 3 (m + 1) samples (scipy's default 3·max(len(a), len(b)) for the designed
/// b, a). Each pass starts in the steady state for a constant input equal to its first
/// sample (scipy's lfilter_zi scaled by that sample), so a constant signal passes unchanged.
///
/// Missing samples. NaN (or ±inf) samples split the signal into runs of consecutive finite
/// samples; every run is filtered on its own and never across a gap; missing samples stay
/// NaN. A run of L ≤ pad samples is padded with L − 1 samples instead (what
/// scipy.signal.filtfilt(..., padlen=L−1) does); a run of 1 sample is returned unchanged.
/// Short runs are reported in FiltfiltStats so a stage can warn about them.

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "kinelab/math/central_difference.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// One section in direct form II transposed: H(z) = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²).
/// A first-order section has b2 = a2 = 0.
struct Biquad {
  double b0 = 0.0;  ///< numerator, z⁰
  double b1 = 0.0;  ///< numerator, z⁻¹
  double b2 = 0.0;  ///< numerator, z⁻²
  double a1 = 0.0;  ///< denominator, z⁻¹ (a0 = 1)
  double a2 = 0.0;  ///< denominator, z⁻²
};

/// A designed low-pass Butterworth filter, ready for zero-lag application.
struct KINELAB_TOOLKIT_EXPORT ButterworthDesign {
  int total_order = 0;           ///< order of the zero-lag filter, 2 · pass_order
  int pass_order = 0;            ///< order m of one pass
  double sample_rate_hz = 0.0;   ///< fs
  double cutoff_hz = 0.0;        ///< f_c: where the zero-lag filter is −3 dB
  double pass_cutoff_hz = 0.0;   ///< f_p: where one pass is −3 dB (tan(π f_p/fs) = tan(π f_c/fs) / C)
  double correction = 0.0;       ///< Winter's C = (2^(1/2) − 1)^(1/(2m))
  std::vector<Biquad> sections;  ///< the pass as a cascade, ⌈m/2⌉ sections
  std::vector<double> b;         ///< the pass as one transfer function: numerator, m + 1 coefficients
  std::vector<double> a;         ///< denominator, m + 1 coefficients, a[0] = 1

  /// Complex response of one pass at `f_hz`: H_pass(e^{j 2π f / fs}).
  std::complex<double> pass_response(double f_hz) const;
  /// Amplitude of the zero-lag filter at `f_hz`: |H_pass|² (real, no phase).
  double zero_lag_gain(double f_hz) const;
  /// Odd-reflection pad length per end of a long run, 3 (m + 1) samples.
  int pad_samples() const { return 3 * (pass_order + 1); }
};

/// Designs the zero-lag low-pass of total order `total_order` (even, >= 2) that is −3 dB at
/// `cutoff_hz` when run forwards and backwards at `sample_rate_hz`. Throws kinelab::Error
/// when the order is odd or < 2, or when the cutoff is not in (0, sample_rate_hz / 2).
KINELAB_TOOLKIT_EXPORT ButterworthDesign design_zero_lag_butterworth(int total_order, double cutoff_hz,
                                                                 double sample_rate_hz);

/// What zero-lag filtering of one signal found.
struct FiltfiltStats {
  int runs = 0;        ///< runs of finite samples filtered
  int short_runs = 0;  ///< runs no longer than the pad length (padded with length − 1 samples)
  int missing = 0;     ///< missing (non-finite) samples, left missing
};

/// Zero-lag (forward–backward) filtering of `x` with `design`, run by run (see the file
/// comment for padding, initial state and gaps). Same length as `x`. `stats`, when given,
/// receives the counts.
KINELAB_TOOLKIT_EXPORT Eigen::VectorXd filtfilt(const ButterworthDesign& design, const ConstSampleView& x,
                                            FiltfiltStats* stats = nullptr);

}  // namespace kinelab::math
