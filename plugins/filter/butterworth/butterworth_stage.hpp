#pragma once
// The stage of filter.butterworth: zero-lag low-pass of Points3D trajectories and/or Series.
#include <string>
#include <vector>

#include <kinelab/kinelab.hpp>
#include <kinelab/math/residual_analysis.hpp>

namespace kinelab_filter {

/// How the cutoff is chosen.
enum class CutoffMode { invalid = 0, fixed, automatic };

/// Validated settings of one filter.butterworth stage.
struct ButterworthSettings {
  int total_order = 4;                       ///< order of the zero-lag filter
  double cutoff_hz = 6.0;                    ///< fixed cutoff
  CutoffMode mode = CutoffMode::fixed;       ///< fixed or per-channel residual analysis
  kinelab::math::ResidualAnalysisOptions auto_options;  ///< residual analysis settings (auto)
  std::vector<std::string> series_names;     ///< series to filter; empty: all
};

/// Filters every landmark of `points` (X, Y, Z together) and every series of `series`.
class ButterworthStage final : public kinelab::Stage {
 public:
  explicit ButterworthStage(ButterworthSettings settings) : settings_(settings) {}
  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override;
  /// `series_names` must name series of the input; the filtered data keeps its landmarks
  /// and series names.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions& inputs) const override;

 private:
  ButterworthSettings settings_;
};

}  // namespace kinelab_filter
