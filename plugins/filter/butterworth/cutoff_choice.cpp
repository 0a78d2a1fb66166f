#include "cutoff_choice.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>

#include <kinelab/error.hpp>

namespace kinelab_filter {

CutoffChoice choose_cutoff_by_residuals(const std::string& name, const std::string& unit,
                                        const std::vector<Eigen::VectorXd>& channels, double fps,
                                        const kinelab::math::ResidualAnalysisOptions& options) {
  CutoffChoice c{name, std::nullopt, 0.0, unit, 0, "residual analysis"};
  for (Eigen::Index i = 0; i < (channels.empty() ? 0 : channels.front().size()); ++i)
    if (std::isfinite(channels.front()[i])) ++c.samples;
  if (c.samples == 0) {
    c.note = "all missing";
    return c;
  }
  const kinelab::math::ResidualAnalysis ra = kinelab::math::residual_analysis(channels, fps, options);
  if (!ra.chosen_cutoff_hz)
    throw kinelab::DataError("'" + name + "': residual analysis found no cutoff: " + ra.failure +
                             "; filter it with cutoff: fixed and an explicit cutoff_hz");
  c.cutoff_hz = ra.chosen_cutoff_hz;
  c.noise_rms = ra.noise_rms;
  return c;
}

void write_cutoff_csv(std::ostream& os, const std::vector<CutoffChoice>& choices) {
  os << "channel,cutoff_hz,noise_rms,unit,samples,method\n";
  os << std::setprecision(10);
  for (const CutoffChoice& c : choices) {
    os << c.channel << ',';
    if (c.cutoff_hz) os << *c.cutoff_hz;
    os << ',' << c.noise_rms << ',' << c.unit << ',' << c.samples << ',' << c.note << '\n';
  }
}

}  // namespace kinelab_filter
