#pragma once
/// \file
/// Natural cubic splines over sampled runs: the paper's method for unifying frame rates
/// ("フィルムスピードが異なる場合は，スプライン補間により指定されたフィルムスピードに統一",
/// section 2) and for filling short gaps.
///
/// Through knots (t_i, y_i), i = 0..n−1, t strictly increasing, h_i = t_{i+1} − t_i, the
/// spline is on [t_i, t_{i+1}], with a = (t_{i+1} − x)/h_i and b = (x − t_i)/h_i,
///   S(x) = a y_i + b y_{i+1} + ((a³ − a) M_i + (b³ − b) M_{i+1}) h_i² / 6,
/// where the second derivatives M solve the tridiagonal system (C² continuity)
///   h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1}
///     = 6 ((y_{i+1} − y_i)/h_i − (y_i − y_{i−1})/h_{i−1}),  i = 1..n−2,
/// with the natural end conditions M_0 = M_{n−1} = 0 (scipy's CubicSpline with
/// bc_type='natural'). Two knots give the straight line through them. The system is
/// strictly diagonally dominant, so the Thomas algorithm without pivoting is stable.
/// An interval is evaluated in power form about its left knot (as scipy's PPoly),
/// S(x) = y_i + b_i d + c_i d² + e_i d³ with d = x − t_i, c_i = M_i / 2,
/// e_i = (M_{i+1} − M_i) / (6 h_i), b_i = (y_{i+1} − y_i)/h_i − h_i (2 M_i + M_{i+1}) / 6,
/// so an evaluation is three multiply-adds; at a knot the value is y_i exactly. The
/// coefficients of an interval are formed when it is evaluated (evaluate_sorted: once per
/// interval it visits), so a fit costs O(knots) and evaluating a few points little more.
///
/// Gaps: missing samples (NaN) split a signal into runs of valid samples. A gap of at most
/// `max_gap` missing samples between two runs may be bridged by one spline through the
/// valid samples on both sides; a longer gap is never bridged, and nothing is extrapolated
/// before the first or after the last valid sample of a bridged segment.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "kinelab/math/sample_runs.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::math {

/// A natural cubic spline. Fit once, evaluate anywhere; refitting reuses the storage, so
/// a spline object reused over many runs allocates only while it grows.
class KINELAB_TOOLKIT_EXPORT NaturalCubicSpline {
 public:
  /// A spline with no knots (fit it before evaluating).
  NaturalCubicSpline();
  /// Fits through knots `t` (strictly increasing, finite) and values `y` (finite), at
  /// least 2 of each. Throws kinelab::Error when the sizes differ, there are fewer than 2
  /// knots, or `t` does not increase.
  NaturalCubicSpline(std::span<const double> t, std::span<const double> y);
  /// A copy of `other` (knots, values and factorisation).
  NaturalCubicSpline(const NaturalCubicSpline& other);
  /// Takes over `other`'s storage; `other` may then only be assigned to or destroyed.
  NaturalCubicSpline(NaturalCubicSpline&& other) noexcept;
  /// Copies `other`.
  NaturalCubicSpline& operator=(const NaturalCubicSpline& other);
  /// Takes over `other`'s storage.
  NaturalCubicSpline& operator=(NaturalCubicSpline&& other) noexcept;
  ~NaturalCubicSpline();

  /// Refits (same rules as the constructor).
  void fit(std::span<const double> t, std::span<const double> y);
  /// Fits values `y` on the knots of `other` (which must have been fitted, `y` of its
  /// size), reusing its factorisation of the system: the same spline as fit(other's knots,
  /// y), about twice as fast. For the coordinates of one landmark, which share knots.
  void fit_on_knots_of(const NaturalCubicSpline& other, std::span<const double> y);

  /// Value at `x`. Inside [front(), back()] this is the spline; outside, the end
  /// polynomial pieces continued (callers in kinelab never evaluate outside).
  double operator()(double x) const;
  /// First derivative at `x`.
  double derivative(double x) const;
  /// Values at `x` (non-decreasing), written to `out` (same size): one pass over the
  /// knots, O(knots + points).
  void evaluate_sorted(std::span<const double> x, std::span<double> out) const;

  /// Number of knots (0 before the first fit).
  std::size_t knots() const;
  /// First knot.
  double front() const;
  /// Last knot.
  double back() const;
  /// Second derivatives M_i at the knots (M_0 = M_{n−1} = 0).
  const std::vector<double>& second_derivatives() const;

 private:
  struct Impl;                  // knots, values, second derivatives, factorised system
  std::unique_ptr<Impl> impl_;  // pimpl: the layout can change without breaking plugins
};

/// Maximal runs of consecutive samples i in [0, n) for which `valid(i)` is true, in order.
template <class ValidFn>
std::vector<SampleRun> valid_runs(Eigen::Index n, ValidFn&& valid) {
  std::vector<SampleRun> runs;
  Eigen::Index i = 0;
  while (i < n) {
    while (i < n && !valid(i)) ++i;
    const Eigen::Index begin = i;
    while (i < n && valid(i)) ++i;
    if (i > begin) runs.push_back({begin, i - begin});
  }
  return runs;
}

/// Merges consecutive runs separated by at most `max_gap` missing samples into one
/// segment [begin, begin + length) (which then contains those short gaps). Runs separated
/// by a longer gap stay in different segments. `runs` must be in order and disjoint.
/// `max_gap` <= 0 returns the runs unchanged.
KINELAB_TOOLKIT_EXPORT std::vector<SampleRun> bridge_gaps(const std::vector<SampleRun>& runs, Eigen::Index max_gap);

}  // namespace kinelab::math
