#include "kinelab/math/cubic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "kinelab/error.hpp"

namespace kinelab::math {
namespace {

/// Power form of interval i: S(x) = y + d (b + d (c + d e)), d = x − t (see the header).
struct Piece {
  double t, y, b, c, e;
};

Piece piece(const std::vector<double>& t, const std::vector<double>& y, const std::vector<double>& m,
            const std::vector<double>& inv_h, std::size_t i) {
  const double h = t[i + 1] - t[i];
  return {t[i], y[i], (y[i + 1] - y[i]) * inv_h[i] - h * (2.0 * m[i] + m[i + 1]) / 6.0, 0.5 * m[i],
          (m[i + 1] - m[i]) * inv_h[i] / 6.0};
}

/// S(x) on the piece, whose interval ends at knot (t_end, y_end).
double value_at(const Piece& p, double t_end, double y_end, double x) {
  if (x == t_end) return y_end;  // the last knot: exactly its value
  const double d = x - p.t;
  return p.y + d * (p.b + d * (p.c + d * p.e));
}

}  // namespace

/// The knots, values, second derivatives and the factorised system of a spline.
struct NaturalCubicSpline::Impl {
  /// Factorises the tridiagonal system of the knots t_ (Thomas algorithm).
  void factorise();
  /// Second derivatives and power-form coefficients for the values y_ (after factorise).
  void solve();
  /// Interval i with t_i <= x < t_{i+1}, clamped to [0, n−2].
  std::size_t interval(double x) const;

  std::vector<double> t_, y_, m_;
  std::vector<double> inv_h_;    // 1 / h_i per interval
  std::vector<double> sup_;      // Thomas algorithm's modified super-diagonal c'_i
  std::vector<double> inv_den_;  // Thomas algorithm's 1 / (modified diagonal) per row
};

NaturalCubicSpline::NaturalCubicSpline() : impl_(std::make_unique<Impl>()) {}
NaturalCubicSpline::NaturalCubicSpline(std::span<const double> t, std::span<const double> y) : NaturalCubicSpline() {
  fit(t, y);
}
NaturalCubicSpline::NaturalCubicSpline(const NaturalCubicSpline& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
NaturalCubicSpline::NaturalCubicSpline(NaturalCubicSpline&&) noexcept = default;
NaturalCubicSpline& NaturalCubicSpline::operator=(const NaturalCubicSpline& other) {
  if (this == &other) return *this;
  if (impl_) *impl_ = *other.impl_;  // reuses this spline's storage
  else impl_ = std::make_unique<Impl>(*other.impl_);  // this one was moved from
  return *this;
}
NaturalCubicSpline& NaturalCubicSpline::operator=(NaturalCubicSpline&&) noexcept = default;
NaturalCubicSpline::~NaturalCubicSpline() = default;

std::size_t NaturalCubicSpline::knots() const { return impl_->t_.size(); }
double NaturalCubicSpline::front() const { return impl_->t_.front(); }
double NaturalCubicSpline::back() const { return impl_->t_.back(); }
const std::vector<double>& NaturalCubicSpline::second_derivatives() const { return impl_->m_; }

void NaturalCubicSpline::fit(std::span<const double> t, std::span<const double> y) {
  const std::size_t n = t.size();
  if (y.size() != n)
    throw Error("NaturalCubicSpline: " + std::to_string(n) + " knots but " + std::to_string(y.size()) + " values");
  if (n < 2) throw Error("NaturalCubicSpline: needs at least 2 knots, got " + std::to_string(n));
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!(t[i + 1] > t[i]))
      throw Error("NaturalCubicSpline: knots must increase (t[" + std::to_string(i + 1) + "] <= t[" +
                  std::to_string(i) + "])");
  impl_->t_.assign(t.begin(), t.end());
  impl_->y_.assign(y.begin(), y.end());
  impl_->factorise();
  impl_->solve();
}

void NaturalCubicSpline::fit_on_knots_of(const NaturalCubicSpline& other_spline, std::span<const double> y) {
  const Impl& other = *other_spline.impl_;
  Impl& self = *impl_;
  if (other.t_.size() < 2) throw Error("NaturalCubicSpline::fit_on_knots_of: the other spline is not fitted");
  if (y.size() != other.t_.size())
    throw Error("NaturalCubicSpline::fit_on_knots_of: " + std::to_string(other.t_.size()) + " knots but " +
                std::to_string(y.size()) + " values");
  if (&self != &other) {
    self.t_ = other.t_;
    self.inv_h_ = other.inv_h_;
    self.sup_ = other.sup_;
    self.inv_den_ = other.inv_den_;
  }
  self.y_.assign(y.begin(), y.end());
  self.solve();
}

void NaturalCubicSpline::Impl::factorise() {
  // Rows i = 1..n-2 of h_{i-1} M_{i-1} + 2(h_{i-1} + h_i) M_i + h_i M_{i+1} = r_i, with
  // M_0 = M_{n-1} = 0 dropping the first sub- and the last super-diagonal term. Forward
  // elimination depends on the knots only: c'_i = h_i / den_i, den_i = 2(h_{i-1} + h_i) - h_{i-1} c'_{i-1}.
  // Knots are mostly evenly spaced (frames), and then c'_i reaches a fixed point within ~15
  // rows: a row whose inputs (h_{i-1}, h_i, c'_{i-1}) equal the previous row's has its
  // results too, so they are copied instead of divided again (the same bits, without the
  // division's latency on the critical path).
  const std::size_t n = t_.size();
  inv_h_.resize(n - 1);
  double last_h = 0.0, last_inv_h = 0.0;  // knots increase, so h > 0 never equals 0.0
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = t_[i + 1] - t_[i];
    if (h != last_h) {
      last_h = h;
      last_inv_h = 1.0 / h;
    }
    inv_h_[i] = last_inv_h;
  }
  sup_.assign(n, 0.0);
  inv_den_.assign(n, 0.0);
  // The previous row's inputs and results; h > 0, so -1 matches no row.
  double seen_h_prev = -1.0, seen_h = -1.0, seen_sub = -1.0, seen_sup_prev = -1.0, seen_inv = 0.0, seen_sup = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h_prev = t_[i] - t_[i - 1], h = t_[i + 1] - t_[i];
    const double sub = (i == 1) ? 0.0 : h_prev;
    const double sup_prev = sup_[i - 1];
    if (h_prev != seen_h_prev || h != seen_h || sub != seen_sub || sup_prev != seen_sup_prev) {
      seen_h_prev = h_prev;
      seen_h = h;
      seen_sub = sub;
      seen_sup_prev = sup_prev;
      seen_inv = 1.0 / (2.0 * (h_prev + h) - sub * sup_prev);
      seen_sup = h * seen_inv;
    }
    inv_den_[i] = seen_inv;
    sup_[i] = (i + 2 == n) ? 0.0 : seen_sup;
  }
}

void NaturalCubicSpline::Impl::solve() {
  const std::size_t n = t_.size();
  m_.assign(n, 0.0);
  if (n > 2) {  // n == 2: M_0 = M_1 = 0, the straight line
    // Forward: d'_i = (r_i - h_{i-1} d'_{i-1}) / den_i; back: M_i = d'_i - c'_i M_{i+1}.
    double slope_prev = (y_[1] - y_[0]) * inv_h_[0];
    // The recurrence is the critical path; on evenly spaced knots sub is 1 and sub · M
    // is M exactly, so the multiplication is left out there.
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double slope = (y_[i + 1] - y_[i]) * inv_h_[i];
      const double sub = (i == 1) ? 0.0 : t_[i] - t_[i - 1];
      const double carried = sub == 1.0 ? m_[i - 1] : sub * m_[i - 1];
      m_[i] = (6.0 * (slope - slope_prev) - carried) * inv_den_[i];
      slope_prev = slope;
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
      m_[i] -= sup_[i] * m_[i + 1];
      if (i == 1) break;
    }
  }
}

std::size_t NaturalCubicSpline::Impl::interval(double x) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), x);
  const auto idx = static_cast<std::size_t>(it - t_.begin());
  if (idx == 0) return 0;
  return std::min(idx - 1, t_.size() - 2);
}

double NaturalCubicSpline::operator()(double x) const {
  const Impl& s = *impl_;
  if (s.t_.size() < 2) throw Error("NaturalCubicSpline: evaluated before fit");
  const std::size_t i = s.interval(x);
  return value_at(piece(s.t_, s.y_, s.m_, s.inv_h_, i), s.t_[i + 1], s.y_[i + 1], x);
}

double NaturalCubicSpline::derivative(double x) const {
  const Impl& s = *impl_;
  if (s.t_.size() < 2) throw Error("NaturalCubicSpline: evaluated before fit");
  const Piece p = piece(s.t_, s.y_, s.m_, s.inv_h_, s.interval(x));
  const double d = x - p.t;
  return p.b + d * (2.0 * p.c + 3.0 * d * p.e);
}

void NaturalCubicSpline::evaluate_sorted(std::span<const double> x, std::span<double> out) const {
  const Impl& s = *impl_;
  if (s.t_.size() < 2) throw Error("NaturalCubicSpline: evaluated before fit");
  if (out.size() != x.size())
    throw Error("NaturalCubicSpline::evaluate_sorted: " + std::to_string(x.size()) + " points but " +
                std::to_string(out.size()) + " outputs");
  if (x.empty()) return;
  std::size_t i = s.interval(x[0]);
  const std::size_t last = s.t_.size() - 2;
  Piece p = piece(s.t_, s.y_, s.m_, s.inv_h_, i);
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (i < last && x[k] >= s.t_[i + 1]) {
      do ++i;
      while (i < last && x[k] >= s.t_[i + 1]);
      p = piece(s.t_, s.y_, s.m_, s.inv_h_, i);  // only the pieces evaluated are ever formed
    }
    out[k] = value_at(p, s.t_[i + 1], s.y_[i + 1], x[k]);
  }
}

std::vector<SampleRun> bridge_gaps(const std::vector<SampleRun>& runs, Eigen::Index max_gap) {
  std::vector<SampleRun> segments;
  for (const auto& run : runs) {
    if (!segments.empty() && max_gap > 0) {
      auto& last = segments.back();
      const Eigen::Index gap = run.begin - (last.begin + last.length);
      if (gap <= max_gap) {
        last.length = run.begin + run.length - last.begin;
        continue;
      }
    }
    segments.push_back(run);
  }
  return segments;
}

}  // namespace kinelab::math
