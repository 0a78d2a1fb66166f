// bench.passthrough: the host benchmark's pass-through stage. It logs (at debug level) where
// the Points3D it received lives and where the one it hands on lives: the same object,
// unchanged. With `copy: true` it hands on a deep copy instead: the benchmark's control that
// the addresses it compares do tell objects apart.
#include <memory>

#include <kinelab/kinelab.hpp>

#include "address_message.hpp"

namespace {

class PassthroughStage final : public kinelab::Stage {
 public:
  explicit PassthroughStage(bool copy) : copy_(copy) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    auto points = inputs.one<kinelab::Points3D>("points");
    ctx.log().debug(kinelab::bench::address_message("received", *points));
    auto handed = copy_ ? std::make_shared<const kinelab::Points3D>(*points) : std::move(points);
    ctx.log().debug(kinelab::bench::address_message("handed", *handed));
    kinelab::Outputs out;
    out.add("points", std::move(handed));
    return out;
  }

 private:
  bool copy_;
};

class PassthroughPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "bench.passthrough",
        .kind = kinelab::PluginKind::conditioning,
        .version = "1.0.0",
        .summary = "Hands its Points3D on unchanged (host benchmark)",
        .doc = {},
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "any 3D trajectories"}},
        .outputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "the same object"}},
        .params = {kinelab::ParamSpec::boolean("copy", "Hand on a deep copy instead (the benchmark's control)")
                       .def(false)},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    return std::make_unique<PassthroughStage>(params.boolean("copy"));
  }
};

}  // namespace

KINELAB_PLUGIN(PassthroughPlugin)
