// lab.two_trials: compares a dynamic trial with a static one, a metric a lab writes out of
// tree. Two input ports of one kind (Points3D), so a config must name them:
//   inputs: {points: dynamic_trial, reference: static_trial}
// It writes "<stage>.ports.txt": for each port, the frames and landmark names it received.
#include <memory>
#include <ostream>

#include <kinelab/plugin.hpp>

namespace {

void write_trial(std::ostream& out, const char* port, const kinelab::Points3D& p) {
  out << port << ": " << p.frames() << " frames,";
  for (const auto& l : p.landmarks) out << " " << l;
  out << "\n";
}

class TwoTrialsStage final : public kinelab::Stage {
 public:
  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    auto dynamic_trial = inputs.one<kinelab::Points3D>("points");
    auto static_trial = inputs.one<kinelab::Points3D>("reference");
    ctx.write_artifact(ctx.stage_id() + ".ports.txt", "what arrived on each input port", [&](std::ostream& out) {
      write_trial(out, "points", *dynamic_trial);
      write_trial(out, "reference", *static_trial);
    });
    return {};
  }
};

class TwoTrialsPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "lab.two_trials",
        .kind = kinelab::PluginKind::metric,
        .version = "1.0.0",
        .summary = "Compares a dynamic trial with a static one (out-of-tree test plugin)",
        .doc = "",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "the dynamic trial"},
                   {"reference", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "the static trial"}},
        .outputs = {},
        .params = {},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params&, const kinelab::StageSetup&) const override {
    return std::make_unique<TwoTrialsStage>();
  }
};

}  // namespace

KINELAB_PLUGIN(TwoTrialsPlugin)
