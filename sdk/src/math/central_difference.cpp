// Finite-difference derivatives; formulas and their errors are in central_difference.hpp.
#include "kinelab/math/central_difference.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "kinelab/error.hpp"
#include "kinelab/math/sample_runs.hpp"
#include "kinelab/number_text.hpp"

namespace kinelab::math {
namespace {

void check_step(double step_s) {
  if (!(std::isfinite(step_s) && step_s > 0.0))
    throw Error("finite differences need a positive sample step, got " + number_text(step_s) + " s");
}

}  // namespace

Eigen::VectorXd central_difference(const ConstSampleView& x, double step_s) {
  check_step(step_s);
  Eigen::VectorXd d = Eigen::VectorXd::Constant(x.size(), std::numeric_limits<double>::quiet_NaN());
  const double two_h = 2.0 * step_s;
  for (const SampleRun& run : finite_runs(x)) {
    const Eigen::Index a = run.begin;
    const Eigen::Index n = run.length;
    if (n == 1) continue;  // no derivative from one sample
    if (n == 2) {
      const double slope = (x[a + 1] - x[a]) / step_s;
      d[a] = slope;
      d[a + 1] = slope;
      continue;
    }
    for (Eigen::Index i = a + 1; i < a + n - 1; ++i) d[i] = (x[i + 1] - x[i - 1]) / two_h;
    const Eigen::Index e = a + n - 1;
    d[a] = (-3.0 * x[a] + 4.0 * x[a + 1] - x[a + 2]) / two_h;
    d[e] = (3.0 * x[e] - 4.0 * x[e - 1] + x[e - 2]) / two_h;
  }
  return d;
}

Eigen::VectorXd central_second_difference(const ConstSampleView& x, double step_s) {
  check_step(step_s);
  Eigen::VectorXd d = Eigen::VectorXd::Constant(x.size(), std::numeric_limits<double>::quiet_NaN());
  const double h2 = step_s * step_s;
  for (const SampleRun& run : finite_runs(x)) {
    const Eigen::Index a = run.begin;
    const Eigen::Index n = run.length;
    if (n < 3) continue;
    for (Eigen::Index i = a + 1; i < a + n - 1; ++i) d[i] = (x[i + 1] - 2.0 * x[i] + x[i - 1]) / h2;
    const Eigen::Index e = a + n - 1;
    if (n == 3) {
      d[a] = d[a + 1];
      d[e] = d[a + 1];
      continue;
    }
    d[a] = (2.0 * x[a] - 5.0 * x[a + 1] + 4.0 * x[a + 2] - x[a + 3]) / h2;
    d[e] = (2.0 * x[e] - 5.0 * x[e - 1] + 4.0 * x[e - 2] - x[e - 3]) / h2;
  }
  return d;
}

}  // namespace kinelab::math
