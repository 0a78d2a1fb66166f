// Winter's residual analysis (method in residual_analysis.hpp).
#include "kinelab/math/residual_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kinelab/error.hpp"
#include "kinelab/math/butterworth.hpp"
#include "kinelab/math/sample_runs.hpp"
#include "kinelab/number_text.hpp"

namespace kinelab::math {
namespace {

void check_options(const ResidualAnalysisOptions& o, double sample_rate_hz) {
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0))
    throw Error("residual analysis needs a positive sample rate, got " + number_text(sample_rate_hz) + " Hz");
  if (o.total_order < 2 || o.total_order % 2 != 0)
    throw Error("residual analysis: the filter order must be even and >= 2, got " + std::to_string(o.total_order));
  if (o.steps < 10) throw Error("residual analysis: steps must be >= 10, got " + std::to_string(o.steps));
  if (!(o.tail_from > 0.0 && o.tail_from < o.tail_to && o.tail_to < 1.0))
    throw Error("residual analysis: the noise tail must satisfy 0 < tail_from < tail_to < 1 (fractions of "
                "the Nyquist frequency), got " + number_text(o.tail_from) + " .. " + number_text(o.tail_to));
}

}  // namespace

ResidualAnalysis residual_analysis(const std::vector<Eigen::VectorXd>& channels, double sample_rate_hz,
                                   const ResidualAnalysisOptions& options) {
  check_options(options, sample_rate_hz);
  ResidualAnalysis ra;
  const double nyquist_hz = sample_rate_hz / 2.0;
  ra.tail_from_hz = options.tail_from * nyquist_hz;
  ra.tail_to_hz = options.tail_to * nyquist_hz;

  Eigen::Index finite = 0;
  Eigen::Index longest_run = 0;
  for (const Eigen::VectorXd& c : channels)
    for (const SampleRun& r : finite_runs(c)) {
      finite += r.length;
      longest_run = std::max(longest_run, r.length);
    }
  const int pad = 3 * (options.total_order / 2 + 1);
  if (longest_run <= pad) {
    ra.failure = "too few samples: the longest run of present samples has " + std::to_string(longest_run) +
                 ", residual analysis needs more than " + std::to_string(pad);
    return ra;
  }

  for (int k = 1; k < options.steps; ++k) {
    const double fc = nyquist_hz * k / options.steps;
    const ButterworthDesign design = design_zero_lag_butterworth(options.total_order, fc, sample_rate_hz);
    double sum_sq = 0.0;
    for (const Eigen::VectorXd& c : channels) {
      const Eigen::VectorXd smooth = filtfilt(design, c);
      for (Eigen::Index i = 0; i < c.size(); ++i)
        if (std::isfinite(c[i])) sum_sq += (c[i] - smooth[i]) * (c[i] - smooth[i]);
    }
    ra.cutoff_hz.push_back(fc);
    ra.residual.push_back(std::sqrt(sum_sq / static_cast<double>(finite)));
  }

  // Least-squares line through the noise tail.
  double n = 0.0, sf = 0.0, sr = 0.0, sff = 0.0, sfr = 0.0;
  for (std::size_t i = 0; i < ra.cutoff_hz.size(); ++i) {
    // Grid point k = i + 1 is in the tail when tail_from <= k / steps <= tail_to (with a
    // tolerance so that e.g. k = 30 of 100 counts as 0.3 whatever the rounding).
    const double fraction = static_cast<double>(i + 1) / options.steps;
    if (fraction < options.tail_from - 1e-12 || fraction > options.tail_to + 1e-12) continue;
    const double f = ra.cutoff_hz[i];
    const double r = ra.residual[i];
    n += 1.0, sf += f, sr += r, sff += f * f, sfr += f * r;
  }
  if (n < 3.0)
    throw Error("residual analysis: only " + std::to_string(static_cast<int>(n)) +
                " grid cutoffs fall in the noise tail; raise steps or widen the tail");
  ra.noise_slope_per_hz = (n * sfr - sf * sr) / (n * sff - sf * sf);
  ra.noise_rms = (sr - ra.noise_slope_per_hz * sf) / n;

  // A signal without variation above rounding (e.g. constant) has nothing to separate.
  double scale = 0.0;
  for (const Eigen::VectorXd& c : channels)
    for (Eigen::Index i = 0; i < c.size(); ++i)
      if (std::isfinite(c[i])) scale = std::max(scale, std::abs(c[i]));
  if (ra.residual.front() <= 1e-10 * scale || ra.residual.front() == 0.0) {
    ra.failure = "the signal does not vary (residual " + number_text(ra.residual.front()) +
                 " at the lowest cutoff): there is nothing to filter";
    return ra;
  }
  const double a = ra.noise_rms;
  if (!(a > 0.0)) {
    ra.failure = "the noise tail of the residual extrapolates to " + number_text(a) +
                 " at 0 Hz (no noise to separate from the signal)";
    return ra;
  }
  if (ra.residual.front() <= a) {
    ra.failure = "the residual at the lowest cutoff (" + number_text(ra.cutoff_hz.front()) +
                 " Hz) is already at the noise level: the signal has no content below the noise tail";
    return ra;
  }
  for (std::size_t i = 1; i < ra.residual.size(); ++i) {
    if (ra.residual[i] > a) continue;
    const double f0 = ra.cutoff_hz[i - 1], f1 = ra.cutoff_hz[i];
    const double r0 = ra.residual[i - 1], r1 = ra.residual[i];
    ra.chosen_cutoff_hz = f0 + (r0 - a) / (r0 - r1) * (f1 - f0);
    return ra;
  }
  ra.failure = "the residual never falls to the noise level " + number_text(a);
  return ra;
}

}  // namespace kinelab::math
