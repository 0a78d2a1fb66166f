// bench.synthetic_points3d: the host benchmark's input stage. It makes one synthetic
// Points3D (100 000 frames x 40 landmarks by default) on its first run and hands the same
// object out on every later run, so the benchmark times the host, not the generator.
#include <memory>

#include <kinelab/kinelab.hpp>

#include "address_message.hpp"
#include "synthetic_points3d.hpp"

namespace {

class SyntheticPoints3dStage final : public kinelab::Stage {
 public:
  SyntheticPoints3dStage(Eigen::Index frames, Eigen::Index landmarks, double fps)
      : frames_(frames), landmarks_(landmarks), fps_(fps) {}

  kinelab::Outputs run(const kinelab::Inputs&, kinelab::StageContext& ctx) override {
    if (!points_)
      points_ = std::make_shared<const kinelab::Points3D>(kinelab::bench::make_synthetic_points3d(frames_, landmarks_, fps_));
    ctx.log().debug(kinelab::bench::address_message("produced", *points_));
    kinelab::Outputs out;
    out.add("points", points_);
    return out;
  }

 private:
  Eigen::Index frames_, landmarks_;
  double fps_;
  std::shared_ptr<const kinelab::Points3D> points_;
};

class SyntheticPoints3dPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    using kinelab::ParamSpec;
    static const kinelab::PluginInfo info{
        .name = "bench.synthetic_points3d",
        .kind = kinelab::PluginKind::input,
        .version = "1.0.0",
        .summary = "Synthetic 3D trajectories for the host benchmark (made once, then shared)",
        .doc = {},
        .inputs = {},
        .outputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "synthetic trajectories (m)"}},
        .params = {ParamSpec::integer("frames", "Number of frames").unit("frames").min(1).def(kinelab::bench::kBenchFrames),
                   ParamSpec::integer("landmarks", "Number of landmarks").min(1).def(kinelab::bench::kBenchLandmarks),
                   ParamSpec::number("fps", "Frame rate").unit("Hz").min(1e-3).def(100.0)},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    return std::make_unique<SyntheticPoints3dStage>(params.integer("frames"), params.integer("landmarks"),
                                                    params.number("fps"));
  }
};

}  // namespace

KINELAB_PLUGIN(SyntheticPoints3dPlugin)
