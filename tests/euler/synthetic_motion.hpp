#pragma once
// Smooth synthetic Euler-angle motion with analytic derivatives, and the analytic time
// derivatives of its rotation matrix (for the differentiation-error bounds of the tests).
#include <array>
#include <cmath>

#include <Eigen/Core>

#include <kinelab/math/euler.hpp>
#include <kinelab/math/rotation.hpp>

namespace kinelab::test {

using kinelab::math::EulerSequence;
namespace km = kinelab::math;

// A smooth motion q(t) = q0 + A sin(w t + p), componentwise, with analytic derivatives.
struct Motion {
  Eigen::Vector3d q0, amp, w, phase;
  Eigen::Vector3d d(int order, double t) const {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      const double x = w[k] * t + phase[k];
      const double wn = std::pow(w[k], order);
      switch (order % 4) {
        case 0: v[k] = amp[k] * wn * std::sin(x); break;
        case 1: v[k] = amp[k] * wn * std::cos(x); break;
        case 2: v[k] = -amp[k] * wn * std::sin(x); break;
        default: v[k] = -amp[k] * wn * std::cos(x); break;
      }
    }
    if (order == 0) v += q0;
    return v;
  }
};

// Time derivatives 0..3 of R_axis(angle(t)) from the angle's derivatives a[0..3]:
// dR/dα = R H (H = hat(e)), so R' = R H a1, R'' = R (H² a1² + H a2),
// R''' = R (H³ a1³ + 3 H² a1 a2 + H a3).
inline std::array<Eigen::Matrix3d, 4> elementary_derivatives(km::Axis axis, const std::array<double, 4>& a) {
  const Eigen::Matrix3d r = km::rotation_about(axis, a[0]);
  const Eigen::Matrix3d h = km::hat(km::unit_vector(axis));
  const Eigen::Matrix3d h2 = h * h, h3 = h2 * h;
  return {r, r * h * a[1], r * (h2 * a[1] * a[1] + h * a[2]),
          r * (h3 * a[1] * a[1] * a[1] + 3.0 * h2 * a[1] * a[2] + h * a[3])};
}

// d^order R / dt^order for R = A(α) B(β) C(γ) by the Leibniz rule.
inline Eigen::Matrix3d rotation_derivative(EulerSequence s, const Motion& m, double t, int order) {
  const auto axes = km::sequence_axes(s);
  std::array<std::array<Eigen::Matrix3d, 4>, 3> e;
  for (int k = 0; k < 3; ++k)
    e[static_cast<std::size_t>(k)] = elementary_derivatives(
        axes[static_cast<std::size_t>(k)], {m.d(0, t)[k], m.d(1, t)[k], m.d(2, t)[k], m.d(3, t)[k]});
  const double fact[4] = {1, 1, 2, 6};
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (int i = 0; i <= order; ++i)
    for (int j = 0; i + j <= order; ++j) {
      const int k = order - i - j;
      sum += fact[order] / (fact[i] * fact[j] * fact[k]) * e[0][static_cast<std::size_t>(i)] *
             e[1][static_cast<std::size_t>(j)] * e[2][static_cast<std::size_t>(k)];
    }
  return sum;
}


}  // namespace kinelab::test
