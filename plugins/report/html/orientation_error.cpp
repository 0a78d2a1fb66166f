#include "orientation_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <kinelab/math/euler.hpp>

namespace kinelab_report {
std::vector<double> orientation_errors_deg(const EulerTriple& computed, const kinelab::io::CsvTable& truth,
                                           std::size_t time_column, const std::size_t (&columns)[3]) {
  constexpr double deg = std::numbers::pi / 180.0;
  const SeriesRef* refs[3] = {&computed.theta, &computed.psi, &computed.phi};
  std::vector<double> out;
  for (std::size_t r = 0; r < truth.rows; ++r) {
    const double t = truth.at(r, time_column);
    Eigen::Vector3d mine, want;
    bool present = true;
    for (int k = 0; k < 3 && present; ++k) {
      mine(k) = value_at(*refs[k], t) * deg;  // the truth's times are the samples' times
      want(k) = truth.at(r, columns[k]) * deg;
      present = std::isfinite(mine(k)) && std::isfinite(want(k));
    }
    if (!present) continue;
    const Eigen::Matrix3d d = kinelab::math::euler_to_matrix(kinelab::math::EulerSequence::XYX, mine).transpose() *
                              kinelab::math::euler_to_matrix(kinelab::math::EulerSequence::XYX, want);
    out.push_back(std::acos(std::clamp((d.trace() - 1.0) / 2.0, -1.0, 1.0)) / deg);
  }
  return out;
}

}  // namespace kinelab_report
