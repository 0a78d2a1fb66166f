#pragma once
// Cutoff per channel group for filter.butterworth: the fixed one, or Winter's residual
// analysis per landmark (its X, Y, Z together) or per series, with a CSV report.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <kinelab/math/residual_analysis.hpp>

namespace kinelab_filter {

/// The cutoff used for one landmark or series, and how it was found.
struct CutoffChoice {
  std::string channel;                 ///< landmark or series name
  std::optional<double> cutoff_hz;     ///< empty when the channel is all missing
  double noise_rms = 0.0;              ///< residual analysis: noise level (signal unit); 0 for fixed
  std::string unit;                    ///< unit of noise_rms
  int samples = 0;                     ///< present samples
  std::string note;                    ///< "fixed", "residual analysis", "all missing"
};

/// Runs the residual analysis over `channels` of the group `name`. Throws kinelab::DataError
/// naming the group when the analysis finds no cutoff.
CutoffChoice choose_cutoff_by_residuals(const std::string& name, const std::string& unit,
                                        const std::vector<Eigen::VectorXd>& channels, double fps,
                                        const kinelab::math::ResidualAnalysisOptions& options);

/// Writes the choices as CSV: `channel,cutoff_hz,noise_rms,unit,samples,method`.
void write_cutoff_csv(std::ostream& os, const std::vector<CutoffChoice>& choices);

}  // namespace kinelab_filter
