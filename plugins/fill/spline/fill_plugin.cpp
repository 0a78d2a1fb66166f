// fill.spline: fills short gaps in 3D trajectories with natural cubic splines.
// A gap is a run of missing frames between two valid frames of a landmark. Gaps of at
// most `max_gap` frames are filled from one spline through every valid frame of the
// joined run (see gap_filling.hpp); longer gaps, and missing frames before the first or
// after the last valid frame, stay missing. Filled samples get residual_px NaN and
// cameras_used 0, which marks them as interpolated.
#include <memory>

#include <kinelab/kinelab.hpp>

#include "gap_filling.hpp"

namespace {

class FillStage final : public kinelab::Stage {
 public:
  explicit FillStage(std::int64_t max_gap) : max_gap_(max_gap) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    const auto points = inputs.one<kinelab::Points3D>("points");
    kinelab_fill::FillReport report;
    auto filled = std::make_shared<kinelab::Points3D>(kinelab_fill::fill_gaps(*points, max_gap_, ctx.threads(), report));
    ctx.log().info("filled " + std::to_string(report.filled) + " samples in " + std::to_string(report.gaps_filled) +
                   " gaps of at most " + std::to_string(max_gap_) + " frames; " + std::to_string(report.gaps_left) +
                   " longer gaps left missing");
    kinelab::Outputs out;
    out.add("points", std::move(filled));
    return out;
  }

  // The filled trajectories keep their landmarks.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions& inputs) const override {
    return kinelab::OutputDescriptions::same_as(inputs, {"points"});
  }

 private:
  std::int64_t max_gap_;
};

class FillPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    using kinelab::ParamSpec;
    static const kinelab::PluginInfo info{
        .name = "fill.spline",
        .kind = kinelab::PluginKind::conditioning,
        .version = "1.0.0",
        .summary = "Fills gaps of up to max_gap frames in 3D trajectories with cubic splines",
        .doc = "For every landmark, gaps (missing frames between two valid frames) of at most `max_gap` "
               "frames are filled with a natural cubic spline through every valid frame of the run they join "
               "(one spline per coordinate). Longer gaps, and missing frames before the first or after the "
               "last valid frame, stay missing: nothing is extrapolated. Filled samples have residual_px NaN "
               "and cameras_used 0, so exports and reports can tell them from measured ones.",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "3D trajectories with gaps"}},
        .outputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "the trajectories, short gaps filled"}},
        .params = {ParamSpec::integer("max_gap", "Longest gap (missing frames in a row) that is filled")
                       .unit("frames")
                       .min(1)
                       .def(10)},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    return std::make_unique<FillStage>(params.integer("max_gap"));
  }
};

}  // namespace

KINELAB_PLUGIN(FillPlugin)
