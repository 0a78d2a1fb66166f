// Low-pass Butterworth design by the bilinear transform with pre-warping, and Winter's
// per-pass cutoff correction for the zero-lag filter (derivation in butterworth.hpp).
#include <cmath>
#include <numbers>
#include <string>

#include "kinelab/error.hpp"
#include "kinelab/math/butterworth.hpp"
#include "kinelab/number_text.hpp"

namespace kinelab::math {
namespace {

constexpr int kPasses = 2;  // forward and backward

// Product of two polynomials in z⁻¹ (coefficient vectors, z⁰ first).
std::vector<double> multiply(const std::vector<double>& p, const std::vector<double>& q) {
  std::vector<double> r(p.size() + q.size() - 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  return r;
}

}  // namespace

std::complex<double> ButterworthDesign::pass_response(double f_hz) const {
  const double omega = 2.0 * std::numbers::pi * f_hz / sample_rate_hz;
  const std::complex<double> z1 = std::polar(1.0, -omega);  // z⁻¹ on the unit circle
  const std::complex<double> z2 = z1 * z1;
  std::complex<double> h = 1.0;
  for (const Biquad& s : sections) h *= (s.b0 + s.b1 * z1 + s.b2 * z2) / (1.0 + s.a1 * z1 + s.a2 * z2);
  return h;
}

double ButterworthDesign::zero_lag_gain(double f_hz) const { return std::norm(pass_response(f_hz)); }

ButterworthDesign design_zero_lag_butterworth(int total_order, double cutoff_hz, double sample_rate_hz) {
  if (total_order < 2 || total_order % 2 != 0)
    throw Error("the zero-lag Butterworth order must be even and at least 2 (it is the total of "
                "both passes), got " + std::to_string(total_order));
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0))
    throw Error("the sample rate must be positive, got " + number_text(sample_rate_hz) + " Hz");
  if (!(cutoff_hz > 0.0 && cutoff_hz < sample_rate_hz / 2.0))
    throw Error("the cutoff " + number_text(cutoff_hz) + " Hz must lie in (0, " +
                number_text(sample_rate_hz / 2.0) + ") Hz, below the Nyquist frequency");

  ButterworthDesign d;
  d.total_order = total_order;
  d.pass_order = total_order / kPasses;
  d.sample_rate_hz = sample_rate_hz;
  d.cutoff_hz = cutoff_hz;
  const int m = d.pass_order;
  const double pi = std::numbers::pi;

  // Winter's correction C = (2^(1/n) − 1)^(1/(2m)), applied to the pre-warped frequency.
  d.correction = std::pow(std::pow(2.0, 1.0 / kPasses) - 1.0, 1.0 / (2.0 * m));
  // K = tan(π f_p / fs): the pre-warped pass cutoff, in units of 2 fs (bilinear s = 2 fs (1 − z⁻¹)/(1 + z⁻¹)).
  const double k = std::tan(pi * cutoff_hz / sample_rate_hz) / d.correction;
  d.pass_cutoff_hz = sample_rate_hz / pi * std::atan(k);

  // Analog prototype: conjugate pole pairs s'² + 2ζ s' + 1 with ζ = sin(π (2i − 1) / (2m)),
  // plus s' + 1 when m is odd; s' = s / Ω_p = (1/K)(1 − z⁻¹)/(1 + z⁻¹) after the transform.
  const double k2 = k * k;
  for (int i = 1; i <= m / 2; ++i) {
    const double zeta = std::sin(pi * (2.0 * i - 1.0) / (2.0 * m));
    const double a0 = 1.0 + 2.0 * zeta * k + k2;
    d.sections.push_back(Biquad{k2 / a0, 2.0 * k2 / a0, k2 / a0, 2.0 * (k2 - 1.0) / a0,
                                (1.0 - 2.0 * zeta * k + k2) / a0});
  }
  if (m % 2 == 1) {
    const double a0 = 1.0 + k;
    d.sections.push_back(Biquad{k / a0, k / a0, 0.0, (k - 1.0) / a0, 0.0});
  }

  d.b = {1.0};
  d.a = {1.0};
  for (const Biquad& s : d.sections) {
    const bool first_order = s.b2 == 0.0 && s.a2 == 0.0;
    d.b = multiply(d.b, first_order ? std::vector<double>{s.b0, s.b1} : std::vector<double>{s.b0, s.b1, s.b2});
    d.a = multiply(d.a, first_order ? std::vector<double>{1.0, s.a1} : std::vector<double>{1.0, s.a1, s.a2});
  }
  return d;
}

}  // namespace kinelab::math
