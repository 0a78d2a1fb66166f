// Zero-lag (forward–backward) application of a designed Butterworth filter, run by run,
// with odd-reflection padding and steady-state initial conditions (see butterworth.hpp).
#include <algorithm>
#include <limits>

#include "kinelab/math/butterworth.hpp"
#include "kinelab/math/sample_runs.hpp"

namespace kinelab::math {
namespace {

// One pass of the cascade over `x`, in place, starting in the steady state of a constant
// input equal to x[0] (scipy's lfilter_zi · x[0] for each section in turn).
void filter_pass(const std::vector<Biquad>& sections, std::vector<double>& x) {
  if (x.empty()) return;
  double u = x[0];  // constant input seen by the current section in the steady state
  for (const Biquad& s : sections) {
    const double gain = (s.b0 + s.b1 + s.b2) / (1.0 + s.a1 + s.a2);  // DC gain of the section
    const double y = gain * u;
    // Direct form II transposed state for a constant input u and output y.
    double z1 = y - s.b0 * u;
    double z2 = s.b2 * u - s.a2 * y;
    for (double& v : x) {
      const double in = v;
      const double out = s.b0 * in + z1;
      z1 = s.b1 * in - s.a1 * out + z2;
      z2 = s.b2 * in - s.a2 * out;
      v = out;
    }
    u = y;
  }
}

}  // namespace

Eigen::VectorXd filtfilt(const ButterworthDesign& design, const ConstSampleView& x, FiltfiltStats* stats) {
  Eigen::VectorXd out = Eigen::VectorXd::Constant(x.size(), std::numeric_limits<double>::quiet_NaN());
  FiltfiltStats counts;
  const std::vector<SampleRun> runs = finite_runs(x);
  Eigen::Index finite = 0;
  std::vector<double> work;
  for (const SampleRun& run : runs) {
    finite += run.length;
    ++counts.runs;
    const Eigen::Index length = run.length;
    const Eigen::Index full_pad = design.pad_samples();
    if (length <= full_pad) ++counts.short_runs;
    if (length == 1) {
      out[run.begin] = x[run.begin];
      continue;
    }
    const Eigen::Index pad = std::min(full_pad, length - 1);
    const double first = x[run.begin];
    const double last = x[run.begin + length - 1];
    work.assign(static_cast<std::size_t>(length + 2 * pad), 0.0);
    // Odd reflection about the end samples (scipy's padtype='odd').
    for (Eigen::Index i = 1; i <= pad; ++i) work[static_cast<std::size_t>(pad - i)] = 2.0 * first - x[run.begin + i];
    for (Eigen::Index i = 0; i < length; ++i) work[static_cast<std::size_t>(pad + i)] = x[run.begin + i];
    for (Eigen::Index i = 1; i <= pad; ++i)
      work[static_cast<std::size_t>(pad + length - 1 + i)] = 2.0 * last - x[run.begin + length - 1 - i];

    filter_pass(design.sections, work);  // forwards
    std::reverse(work.begin(), work.end());
    filter_pass(design.sections, work);  // backwards
    std::reverse(work.begin(), work.end());
    for (Eigen::Index i = 0; i < length; ++i) out[run.begin + i] = work[static_cast<std::size_t>(pad + i)];
  }
  counts.missing = static_cast<int>(x.size() - finite);
  if (stats) *stats = counts;
  return out;
}

}  // namespace kinelab::math
